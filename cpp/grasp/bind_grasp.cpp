// Grasp planning (§5): quality, GA, exhaustive reference, trajectories, whole planner.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <optional>

#include "bindings/numpy_conv.h"
#include "core/errors.h"
#include "core/simd.h"
#include "grasp/epsilon.h"
#include "grasp/exhaustive.h"
#include "grasp/ga.h"
#include "grasp/planner.h"
#include "grasp/quality.h"
#include "grasp/trajectory.h"
#include "vision/image_io.h"

namespace py = pybind11;

namespace vgrasp::bind {

using namespace vgrasp::py_conv;

namespace {

// A random seed from Python: an integer (Python's or NumPy's, not a bool) from 0 to
// 2^63 - 1, as ga.random_seed takes it; anything else is a one-line ConfigError.
unsigned long long seed_arg(const py::object& seed) {
  auto bad = [&seed]() { return bad_random_seed(py::repr(seed).cast<std::string>()); };
  if (PyBool_Check(seed.ptr()) || !PyIndex_Check(seed.ptr())) throw bad();
  const py::object index = py::reinterpret_steal<py::object>(PyNumber_Index(seed.ptr()));
  if (!index) throw py::error_already_set();
  int overflow = 0;
  const long long v = PyLong_AsLongLongAndOverflow(index.ptr(), &overflow);
  if (overflow != 0 || v < 0) throw bad();
  return static_cast<unsigned long long>(v);
}

GraspParams to_params(const py::object& obj) {
  if (!py::isinstance<py::sequence>(obj) || py::isinstance<py::str>(obj))
    throw InputError("s: expected four numbers (s0, s1, s2, s3)");
  const py::sequence seq = obj.cast<py::sequence>();
  if (py::len(seq) != 4) throw InputError("s: expected four numbers, got " + std::to_string(py::len(seq)));
  GraspParams s;
  for (std::size_t i = 0; i < 4; ++i) {
    try {
      s[i] = seq[i].cast<double>();
    } catch (const py::cast_error&) {
      throw InputError("s: expected four numbers");
    }
    if (!std::isfinite(s[i])) throw InputError("s: expected finite values");
  }
  return s;
}

py::tuple params_tuple(const GraspParams& s) { return py::make_tuple(s[0], s[1], s[2], s[3]); }

}  // namespace

void bind_grasp(py::module_& m) {
  py::class_<GraspEvaluation>(m, "GraspEvaluation", "Q, its factors g1..g5 and the quantities behind them (image px).")
      .def_property_readonly("s", [](const GraspEvaluation& e) { return params_tuple(e.s); })
      .def_readonly("Q", &GraspEvaluation::Q)
      .def_property_readonly("g", [](const GraspEvaluation& e) { return std::vector<double>(e.g.begin(), e.g.end()); })
      .def_property_readonly(
          "forces", [](const GraspEvaluation& e) { return std::vector<double>(e.forces.begin(), e.forces.end()); },
          "[m0 = 1, m1, m2, m3]")
      .def_readonly("forces_feasible", &GraspEvaluation::forces_feasible)
      .def_property_readonly("contacts", [](const GraspEvaluation& e) { return points_to_numpy(e.contacts); })
      .def_property_readonly("inward_normals",
                             [](const GraspEvaluation& e) { return points_to_numpy(e.inward_normals); })
      .def_property_readonly(
          "cos_psi", [](const GraspEvaluation& e) { return std::vector<double>(e.cos_psi.begin(), e.cos_psi.end()); })
      .def_property_readonly(
          "tip_fits", [](const GraspEvaluation& e) { return std::vector<bool>(e.tip_fits.begin(), e.tip_fits.end()); },
          "per contact: the fingertip touching there stays out of the object")
      .def_readonly("epsilon", &GraspEvaluation::epsilon,
                    "Ferrari-Canny epsilon (L1, quality.friction); 0: not force closure")
      .def_property_readonly("range_ratio", [](const GraspEvaluation& e) {
        return std::vector<double>(e.range_ratio.begin(), e.range_ratio.end());
      });

  m.def(
      "solve_forces",
      [](const py::object& u, const std::string& model, double limit) {
        Polygon p = numpy_to_points(u, "u");
        if (p.size() != 4) throw InputError("u: expected 4 directions, got " + std::to_string(p.size()));
        ForceModel fm;
        if (model == "paper")
          fm = ForceModel::Paper;
        else if (model == "relaxed")
          fm = ForceModel::Relaxed;
        else
          throw InputError("model: expected \"paper\" or \"relaxed\", got \"" + model + "\"");
        std::array<Vec2, 4> ua{p[0], p[1], p[2], p[3]};
        std::array<double, 4> f;
        const bool ok = solve_forces(ua, fm, limit, f);
        return py::make_tuple(ok, std::vector<double>(f.begin(), f.end()));
      },
      py::arg("u"), py::arg("model") = "paper", py::arg("limit") = 1.0,
      "Force magnitudes [1, m1, m2, m3] for unit directions u_i (4 x 2, centre to contact); returns (feasible, m).");

  py::class_<GraspQuality>(m, "GraspQuality", "Q = g1 g2 g3 g4 g5 of a contour, a hand and [quality] settings.")
      .def(py::init<Contour, Hand, QualityConfig>(), py::arg("contour"), py::arg("hand"),
           py::arg("config") = QualityConfig())
      .def(
          "__call__", [](const GraspQuality& q, const py::object& s) { return q(to_params(s)); }, py::arg("s"),
          "Q alone for s = (s0, s1, s2, s3).")
      .def(
          "evaluate", [](const GraspQuality& q, const py::object& s) { return q.evaluate(to_params(s)); }, py::arg("s"),
          "Q with every component.")
      .def(
          "samples_in_range",
          [](const GraspQuality& q, int f) {
            if (f < 0 || f > 3) throw InputError("finger: expected 0..3, got " + std::to_string(f));
            return q.samples_in_range(f);
          },
          py::arg("finger"), "Contour sample indices inside the finger's range.")
      .def(
          "fitness",
          [](const GraspQuality& q, const py::object& s) {
            bool fc = false;
            const double f = q.fitness(to_params(s), &fc);
            return py::make_tuple(f, fc);
          },
          py::arg("s"), "The search's objective and whether s is force closure: (fitness, force_closure).")
      .def(
          "epsilon", [](const GraspQuality& q, const py::object& s) { return q.epsilon(to_params(s)); }, py::arg("s"),
          "Ferrari-Canny epsilon of the contacts of s.")
      .def_property_readonly("friction", &GraspQuality::friction)
      .def_property_readonly("contour", &GraspQuality::contour)
      .def_property_readonly("hand", &GraspQuality::hand);

  py::class_<GAResult>(m, "GAResult", "Best individual of the final population and the run's history.")
      .def_property_readonly("best_s", [](const GAResult& r) { return params_tuple(r.best_s); })
      .def_readonly("best_q", &GAResult::best_q)
      .def_readonly("history_best", &GAResult::history_best)
      .def_readonly("history_mean", &GAResult::history_mean)
      .def_readonly("evaluations", &GAResult::evaluations)
      .def_readonly("ga_q", &GAResult::ga_q, "best Q of the final population, before the polish")
      .def_readonly("polish_evaluations", &GAResult::polish_evaluations)
      .def_readonly("force_closure", &GAResult::force_closure)
      .def_readonly("force_closure_found", &GAResult::force_closure_found)
      .def_readonly("islands", &GAResult::islands)
      .def_readonly("polished_elites", &GAResult::polished_elites)
      .def_property_readonly("operator_counts", [](const GAResult& r) {
        py::dict d;
        const char* names[5] = {"replication", "crossover", "mutation", "interpolation", "extrapolation"};
        for (std::size_t i = 0; i < 5; ++i) d[names[i]] = r.operator_counts[i];
        return d;
      });

  py::class_<GeneticAlgorithm>(m, "GeneticAlgorithm", "The real-valued GA of §5.1 ([ga] settings).")
      .def(py::init<const GAConfig&>(), py::arg("config") = GAConfig())
      .def(
          "run",
          [](GeneticAlgorithm& ga, const GraspQuality& q, const py::object& seed) {
            const bool given = !seed.is_none();
            const unsigned long long s = given ? seed_arg(seed) : 0;
            py::gil_scoped_release release;
            return GAResult(given ? ga.run(q, s) : ga.run(q));
          },
          py::arg("quality"), py::arg("seed") = py::none(), "Runs the GA; the same seed gives the same result.")
      .def_static(
          "crossover",
          [](const py::object& a, const py::object& b, int point) {
            if (point < 0 || point > 2) throw InputError("point: expected 0, 1 or 2");
            GraspParams c1, c2;
            GeneticAlgorithm::crossover(to_params(a), to_params(b), point, c1, c2);
            return py::make_tuple(params_tuple(c1), params_tuple(c2));
          },
          py::arg("a"), py::arg("b"), py::arg("point"))
      .def_static(
          "interpolate",
          [](const py::object& a, const py::object& b) {
            return params_tuple(GeneticAlgorithm::interpolate(to_params(a), to_params(b)));
          },
          py::arg("a"), py::arg("b"))
      .def_static(
          "extrapolate",
          [](const py::object& x, const py::object& y, double beta) {
            return params_tuple(GeneticAlgorithm::extrapolate(to_params(x), to_params(y), beta));
          },
          py::arg("x"), py::arg("y"), py::arg("beta"))
      .def_static(
          "mutate",
          [](const py::object& a, double sigma, unsigned long long seed) {
            Rng rng(seed);
            return params_tuple(GeneticAlgorithm::mutate(to_params(a), sigma, rng));
          },
          py::arg("a"), py::arg("sigma"), py::arg("seed") = 1);

  py::class_<ExhaustiveResult>(m, "ExhaustiveResult", "Best grasp on the N-per-finger grid.")
      .def_property_readonly("best_s", [](const ExhaustiveResult& r) { return params_tuple(r.best_s); })
      .def_readonly("best_q", &ExhaustiveResult::best_q)
      .def_readonly("samples", &ExhaustiveResult::samples)
      .def_property_readonly(
          "candidates",
          [](const ExhaustiveResult& r) { return std::vector<int>(r.candidates.begin(), r.candidates.end()); })
      .def_readonly("combinations", &ExhaustiveResult::combinations)
      .def_readonly("evaluations", &ExhaustiveResult::evaluations)
      .def_readonly("force_closure", &ExhaustiveResult::force_closure);
  m.def(
      "exhaustive_search",
      [](const GraspQuality& q, int samples, bool fc) {
        py::gil_scoped_release release;
        return exhaustive_search(q, samples, fc);
      },
      py::arg("quality"), py::arg("samples") = 128, py::arg("require_force_closure") = false,
      "Exact best Q over N samples per finger, restricted to the samples inside each finger's range "
      "(with require_force_closure: the best among the force-closure grasps when there is one).");
  m.def(
      "simd_path", []() { return std::string(simd_path_name(simd_path())); },
      "The instruction set the batched grasp quality uses here: \"avx512\", \"avx2\" or \"scalar\" "
      "(every path gives the same values to the bit).");
  m.def(
      "limit_simd_path",
      [](const std::string& cap) {
        const std::optional<SimdPath> p = simd_path_from_name(cap);
        if (!p) throw ConfigError("simd path: expected \"scalar\", \"avx2\" or \"avx512\", got \"" + cap + "\"");
        return std::string(simd_path_name(limit_simd_path(*p)));
      },
      py::arg("cap"),
      "Caps the batched grasp quality's instruction set (\"scalar\", \"avx2\", \"avx512\"; a wider cap than "
      "the processor has means its widest) for the whole process, as the environment variable VGRASP_SIMD does; "
      "returns the cap before.");
  m.def(
      "ferrari_canny_epsilon",
      [](const py::object& contacts, const py::object& normals, const py::object& centre, double mu, double scale) {
        const Polygon p = numpy_to_points(contacts, "contacts"), n = numpy_to_points(normals, "normals");
        if (p.size() != n.size() || p.empty() || p.size() > 4)
          throw InputError("epsilon: expected 1..4 contacts and as many inward normals");
        return ferrari_canny_epsilon(p.data(), n.data(), p.size(), to_vec2(centre, "centre"), mu, scale);
      },
      py::arg("contacts"), py::arg("inward_normals"), py::arg("centre"), py::arg("friction") = 0.5,
      py::arg("torque_scale") = 1.0,
      "Planar Ferrari-Canny epsilon (L1) of up to 4 point contacts with friction; 0 when not force closure.");

  py::class_<Trajectory>(m, "Trajectory",
                         "A finger's path from its start to the fingertip centre at contact (image px).")
      .def_property_readonly("points", [](const Trajectory& t) { return points_to_numpy(t.points); })
      .def_readonly("precontact_index", &Trajectory::precontact_index)
      .def_readonly("clear", &Trajectory::clear)
      .def_readonly("min_clearance_px", &Trajectory::min_clearance_px);
  m.def(
      "plan_trajectories",
      [](const Contour& c, const Hand& h, const GraspEvaluation& g, const TrajectoryConfig& cfg, double tol) {
        auto t = plan_trajectories(c, h, g, cfg, tol);
        return std::vector<Trajectory>(t.begin(), t.end());
      },
      py::arg("contour"), py::arg("hand"), py::arg("grasp"), py::arg("config") = TrajectoryConfig(),
      py::arg("contact_tolerance_px") = 0.5, "The four approach trajectories of a grasp (see Trajectory).");

  py::class_<PlanTiming>(m, "PlanTiming", "Milliseconds per stage.")
      .def_readonly("vision_ms", &PlanTiming::vision_ms)
      .def_readonly("plan_ms", &PlanTiming::plan_ms)
      .def_readonly("trajectory_ms", &PlanTiming::trajectory_ms)
      .def_readonly("total_ms", &PlanTiming::total_ms)
      .def_readonly("decode_ms", &PlanTiming::decode_ms)
      .def_readonly("setup_ms", &PlanTiming::setup_ms)
      .def_readonly("ga_ms", &PlanTiming::ga_ms)
      .def_readonly("polish_ms", &PlanTiming::polish_ms)
      .def_readonly("epsilon_ms", &PlanTiming::epsilon_ms);
  py::class_<PlanResult>(m, "PlanResult", "Everything a plan produced (image pixels).")
      .def_readonly("from_image", &PlanResult::from_image)
      .def_readonly("image_width", &PlanResult::image_width)
      .def_readonly("image_height", &PlanResult::image_height)
      .def_property_readonly(
          "frame", [](const PlanResult& r) { return py::make_tuple(r.frame[0], r.frame[1], r.frame[2], r.frame[3]); })
      .def_property_readonly("seed", [](const PlanResult& r) { return vec2_to_tuple(r.seed); })
      .def_readonly("area_px", &PlanResult::area_px)
      .def_readonly("object_grey", &PlanResult::object_grey)
      .def_readonly("background_grey", &PlanResult::background_grey)
      .def_readonly("contour", &PlanResult::contour)
      .def_readonly("hand", &PlanResult::hand)
      .def_readonly("feasible", &PlanResult::feasible)
      .def_readonly("warning", &PlanResult::warning, "one line when no force-closure grasp was found; empty otherwise")
      .def_readonly("grasp", &PlanResult::grasp)
      .def_readonly("ga", &PlanResult::ga)
      .def_property_readonly(
          "trajectories",
          [](const PlanResult& r) { return std::vector<Trajectory>(r.trajectories.begin(), r.trajectories.end()); })
      .def_readonly("timing", &PlanResult::timing);

  py::class_<Planner>(m, "Planner", "The whole pipeline image -> grasp; keeps its working memory between plans.")
      .def(py::init<const Config&>(), py::arg("config") = Config())
      .def(
          "plan_image",
          [](Planner& p, const py::array& image, const py::object& seed) {
            const cv::Mat view = image_view(image);
            const Vec2 s = to_vec2(seed, "seed");
            py::gil_scoped_release release;
            const auto t0 = std::chrono::steady_clock::now();
            const cv::Mat grey = to_grey(view, true);
            const double d = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
            PlanResult r = p.plan_image(grey, s);
            r.timing.decode_ms = d;
            r.timing.total_ms += d;
            return r;
          },
          py::arg("image"), py::arg("seed"), "Plans on a uint8 grey or RGB array; seed = (x, y) inside the object.")
      .def(
          "plan_file",
          [](Planner& p, const std::string& path, const py::object& seed) {
            const Vec2 s = to_vec2(seed, "seed");
            py::gil_scoped_release release;
            const auto t0 = std::chrono::steady_clock::now();
            const cv::Mat grey = read_grey_image(path);
            const double d = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
            PlanResult r = p.plan_image(grey, s);
            r.timing.decode_ms = d;
            r.timing.total_ms += d;
            return r;
          },
          py::arg("path"), py::arg("seed"), "Plans on an image file (decoded by the core).")
      .def(
          "plan_contour",
          [](Planner& p, const py::object& points) {
            Polygon poly = numpy_to_points(points, "contour");
            py::gil_scoped_release release;
            return p.plan_contour(poly);
          },
          py::arg("points"), "Plans on an N x 2 outline (px); the centre of mass is its area centroid.")
      .def(
          "analyse",
          [](Planner& p, const py::array& image, const py::object& seed) {
            const cv::Mat grey = to_grey(image_view(image), true);
            return p.analyse(grey, to_vec2(seed, "seed"));
          },
          py::arg("image"), py::arg("seed"), "Vision alone: the contour of the object under the seed.")
      .def_property_readonly("config", &Planner::config)
      .def(
          "set_random_seed", [](Planner& p, const py::object& seed) { p.set_random_seed(seed_arg(seed)); },
          py::arg("seed"),
          "Sets ga.random_seed (0 to 2^63 - 1) for the next plans; the rest of the configuration and the working "
          "memory stay.");
  m.def(
      "frame_for_outline",
      [](const py::object& pts) {
        auto f = frame_for_outline(numpy_to_points(pts, "outline"));
        return py::make_tuple(f[0], f[1], f[2], f[3]);
      },
      py::arg("points"), "The frame (x0, y0, width, height) the default hand is laid out in for an outline.");
}

}  // namespace vgrasp::bind
