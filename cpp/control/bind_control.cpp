// Execution (§6) and the simulated trials: kinematics of the hand, trial specification,
// the executor's report and the outcome judged from the simulation's truth.
#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings/numpy_conv.h"
#include "control/executor.h"
#include "control/leds.h"
#include "core/errors.h"
#include "core/profiles.h"
#include "hand/kinematics.h"
#include "sim/trial.h"

namespace py = pybind11;

namespace vgrasp::bind {

using namespace vgrasp::py_conv;

namespace {

cv::Mat grey_view(const py::array& img) {
  cv::Mat m = image_view(img);
  if (m.channels() != 1) throw InputError("image: expected a grey (H x W) uint8 array");
  return m;
}

py::object frame_or_none(const cv::Mat& m) { return m.empty() ? py::none() : py::object(image_to_numpy(m)); }

Strategy parse_strategy(const std::string& s) {
  if (s == "vision") return Strategy::Vision;
  if (s == "tactile") return Strategy::Tactile;
  throw InputError("strategy: expected \"vision\" or \"tactile\", got \"" + s + "\"");
}

}  // namespace

void bind_control(py::module_& m) {
  py::class_<FingerGeometry>(m, "FingerGeometry", "One finger's kinematic description (hand frame, mm, rad).")
      .def_readonly("name", &FingerGeometry::name)
      .def_property_readonly("base_mm", [](const FingerGeometry& g) { return g.base_mm; })
      .def_readonly("heading_rad", &FingerGeometry::heading_rad)
      .def_readonly("link_mm", &FingerGeometry::link_mm)
      .def_readonly("q_min", &FingerGeometry::q_min)
      .def_readonly("q_max", &FingerGeometry::q_max)
      .def_readonly("q_comfort", &FingerGeometry::q_comfort)
      .def_property_readonly("start_mm", [](const FingerGeometry& g) { return g.start_mm; });
  py::class_<HandGeometry>(m, "HandGeometry", "The Utah/MIT-like hand (docs/hand.md).")
      .def_readonly("fingers", &HandGeometry::fingers)
      .def_readonly("tip_radius_mm", &HandGeometry::tip_radius_mm)
      .def_readonly("tip_plane_height_mm", &HandGeometry::tip_plane_height_mm)
      .def_readonly("base_height_mm", &HandGeometry::base_height_mm);
  m.def("default_hand_geometry", &default_hand_geometry, "The default hand geometry.");
  py::class_<FingerKinematics>(m, "FingerKinematics", "Fingertip kinematics in the tip plane (hand frame, mm).")
      .def(
          "forward", [](const FingerKinematics& k, const JointVec& q) { return k.forward(q); }, py::arg("q"),
          "Fingertip centre (x, y, z above the tip plane) for joints q (rad).")
      .def(
          "inverse",
          [](const FingerKinematics& k, const Vec2& p) -> py::object {
            JointVec q{};
            if (!k.inverse(p, q)) return py::none();
            return py::cast(q);
          },
          py::arg("p"), "Joints putting the fingertip at p (mm), or None outside the range.")
      .def("range_margin", &FingerKinematics::range_margin, py::arg("p"),
           "Signed distance to the range boundary (mm, + inside).")
      .def("clamp_to_range", &FingerKinematics::clamp_to_range, py::arg("p"))
      .def_property_readonly("range_centre", &FingerKinematics::range_centre)
      .def_property_readonly("range_polygon",
                             [](const FingerKinematics& k) { return points_to_numpy(k.range_polygon()); })
      .def(
          "range_polygon_inset",
          [](const FingerKinematics& k, double inset_mm) { return points_to_numpy(k.range_polygon_inset(inset_mm)); },
          py::arg("inset_mm"), "The range shrunk by inset_mm on every side (mm), as the planner is given it.")
      .def_property_readonly("geometry", &FingerKinematics::geometry);
  py::class_<HandKinematics>(m, "HandKinematics")
      .def(py::init<const HandGeometry&>(), py::arg("geometry") = default_hand_geometry())
      .def(
          "finger",
          [](const HandKinematics& h, int i) -> const FingerKinematics& {
            if (i < 0 || i > 3) throw InputError("finger: expected 0 (thumb) to 3 (ring), got " + std::to_string(i));
            return h.finger(i);
          },
          py::arg("i"), py::return_value_policy::reference_internal, "Finger i: 0 thumb, 1 index, 2 middle, 3 ring.")
      .def_property_readonly("geometry", &HandKinematics::geometry);

  py::class_<CameraFaults>(m, "CameraFaults", "Faults injected into the simulated camera (frames count from 0).")
      .def(py::init<>())
      .def_readwrite("hide_led_finger", &CameraFaults::hide_led_finger)
      .def_readwrite("hide_led_from", &CameraFaults::hide_led_from)
      .def_readwrite("hide_led_frames", &CameraFaults::hide_led_frames)
      .def_readwrite("drop_frames", &CameraFaults::drop_frames)
      .def_readwrite("extra_noise_sigma", &CameraFaults::extra_noise_sigma)
      .def_readwrite("extra_noise_from", &CameraFaults::extra_noise_from);

  py::class_<CameraModel>(m, "CameraModel", "A pinhole camera (world mm -> image px).")
      .def_readonly("width", &CameraModel::width)
      .def_readonly("height", &CameraModel::height)
      .def_readonly("fx", &CameraModel::fx)
      .def_readonly("fy", &CameraModel::fy)
      .def_readonly("cx", &CameraModel::cx)
      .def_readonly("cy", &CameraModel::cy)
      .def_readonly("R", &CameraModel::R)
      .def_readonly("t", &CameraModel::t)
      .def(
          "project", [](const CameraModel& c, const Eigen::Vector3d& p) { return c.project(p); }, py::arg("world_mm"));

  py::class_<TrialSpec>(m, "TrialSpec",
                        "One simulated trial: object, strategy, placement, camera and noise seeds, faults.")
      .def(py::init<>())
      .def_readwrite("object", &TrialSpec::object)
      .def_property(
          "outline_mm",
          [](const TrialSpec& t) -> py::object {
            return t.outline_mm ? py::object(points_to_numpy(*t.outline_mm)) : py::none();
          },
          [](TrialSpec& t, const py::object& o) {
            if (o.is_none())
              t.outline_mm.reset();
            else
              t.outline_mm = numpy_to_points(o, "outline_mm");
          })
      .def_property(
          "strategy", [](const TrialSpec& t) { return std::string(strategy_name(t.strategy)); },
          [](TrialSpec& t, const std::string& s) { t.strategy = parse_strategy(s); })
      .def_readwrite("position_mm", &TrialSpec::position_mm)
      .def_readwrite("yaw_rad", &TrialSpec::yaw_rad)
      .def_readwrite("camera_seed", &TrialSpec::camera_seed)
      .def_readwrite("noise_seed", &TrialSpec::noise_seed)
      .def_readwrite("faults", &TrialSpec::faults)
      .def_readwrite("keep_frames", &TrialSpec::keep_frames);
  m.def(
      "random_trial",
      [](const std::string& object, const std::string& strategy, std::uint64_t seed, double offset_mm) {
        return random_trial(object, parse_strategy(strategy), seed, offset_mm);
      },
      py::arg("object"), py::arg("strategy") = "vision", py::arg("seed") = 1, py::arg("offset_mm") = 8.0,
      "A trial with the object placed within +-offset_mm at any yaw, camera and noise drawn from seed.");

  py::class_<PhaseReport>(m, "PhaseReport")
      .def_readonly("name", &PhaseReport::name)
      .def_readonly("ok", &PhaseReport::ok)
      .def_readonly("start_s", &PhaseReport::start_s)
      .def_readonly("end_s", &PhaseReport::end_s)
      .def_readonly("message", &PhaseReport::message);
  py::class_<FingerReport>(m, "FingerReport")
      .def_readonly("jacobian", &FingerReport::jacobian)
      .def_readonly("servo_iterations", &FingerReport::servo_iterations)
      .def_readonly("final_image_error_px", &FingerReport::final_image_error_px)
      .def_readonly("contact", &FingerReport::contact)
      .def_readonly("contact_time_s", &FingerReport::contact_time_s)
      .def_readonly("approach_travel_mm", &FingerReport::approach_travel_mm)
      .def_readonly("height_correction_mm", &FingerReport::height_correction_mm,
                    "The table reference's height correction: commanded this far above the model's tip plane, mm")
      .def_readonly("table_found", &FingerReport::table_found,
                    "The table reference felt the table (else the model's height was kept)")
      .def_readonly("target_force_n", &FingerReport::target_force_n)
      .def_readonly("measured_force_n", &FingerReport::measured_force_n)
      .def_readonly("range_margin_min_mm", &FingerReport::range_margin_min_mm)
      .def_readonly("out_of_range_cycles", &FingerReport::out_of_range_cycles)
      .def_readonly("led_lost_frames", &FingerReport::led_lost_frames);
  py::class_<ExecutionReport>(m, "ExecutionReport", "What the executor did and saw, phase by phase.")
      .def_property_readonly("strategy",
                             [](const ExecutionReport& r) { return std::string(strategy_name(r.strategy)); })
      .def_readonly("grasped", &ExecutionReport::grasped)
      .def_readonly("manipulated", &ExecutionReport::manipulated)
      .def_readonly("failed_phase", &ExecutionReport::failed_phase)
      .def_readonly("failure", &ExecutionReport::failure)
      .def_readonly("phases", &ExecutionReport::phases)
      .def_readonly("fingers", &ExecutionReport::fingers)
      .def_readonly("plan", &ExecutionReport::plan)
      .def_readonly("seed_px", &ExecutionReport::seed_px)
      .def_readonly("seed_source", &ExecutionReport::seed_source)
      .def_readonly("plan_attempts", &ExecutionReport::plan_attempts)
      .def_readonly("range_inset_mm", &ExecutionReport::range_inset_mm)
      .def_readonly("grip_n", &ExecutionReport::grip_n)
      .def_readonly("estimated_mass_g", &ExecutionReport::estimated_mass_g)
      .def_readonly("frames", &ExecutionReport::frames)
      .def_readonly("dropped_frames", &ExecutionReport::dropped_frames)
      .def_readonly("sim_time_s", &ExecutionReport::sim_time_s)
      .def_readonly("grasp_tips_mm", &ExecutionReport::grasp_tips_mm)
      .def_readonly("led_search_steps", &ExecutionReport::led_search_steps)
      .def_property_readonly("frame_initial", [](const ExecutionReport& r) { return frame_or_none(r.frame_initial); })
      .def_property_readonly("frame_grasped", [](const ExecutionReport& r) { return frame_or_none(r.frame_grasped); })
      .def_property_readonly("frame_lifted", [](const ExecutionReport& r) { return frame_or_none(r.frame_lifted); });
  py::class_<TrialOutcome>(m, "TrialOutcome", "A trial's report and its outcome judged from the simulation's truth.")
      .def_readonly("spec", &TrialOutcome::spec)
      .def_readonly("report", &TrialOutcome::report)
      .def_readonly("picked_up", &TrialOutcome::picked_up)
      .def_readonly("held", &TrialOutcome::held)
      .def_readonly("lift_height_mm", &TrialOutcome::lift_height_mm)
      .def_readonly("final_height_mm", &TrialOutcome::final_height_mm)
      .def_readonly("contact_force_n", &TrialOutcome::contact_force_n)
      .def_readonly("camera", &TrialOutcome::camera)
      .def_readonly("object_mass_g", &TrialOutcome::object_mass_g)
      .def_readonly("wall_time_s", &TrialOutcome::wall_time_s)
      .def_readonly("sim_time_s", &TrialOutcome::sim_time_s)
      .def_readonly("reason", &TrialOutcome::reason)
      .def_readonly("preshape_led_error_px", &TrialOutcome::preshape_led_error_px,
                    "Truth: each LED's true projection to the planned image goal at the end of the preshape, px")
      .def_readonly("contact_error_mm", &TrialOutcome::contact_error_mm,
                    "Truth: each fingertip's true contact to the planned contact point at the end of the approach, mm")
      .def_readonly("preshape_tip_height_mm", &TrialOutcome::preshape_tip_height_mm,
                    "Truth: each fingertip centre's height above the table at the end of the preshape, mm")
      .def_property_readonly(
          "judge",
          [](const TrialOutcome& o) {
            py::dict d;
            d["lift_lowest_mm"] = o.lift_lowest_mm;
            d["lift_tilt_deg"] = o.lift_tilt_deg;
            d["lift_tips"] = o.lift_tips;
            d["final_lowest_mm"] = o.final_lowest_mm;
            d["final_tilt_deg"] = o.final_tilt_deg;
            d["final_tips"] = o.final_tips;
            return d;
          },
          "What the truth judge saw at the end of the lift and at the end of the trial.")
      .def_property_readonly(
          "truth",
          [](const TrialOutcome& o) {
            // The trial's drawn realism, in the units of the [realism] keys.
            const WorldTruth& t = o.truth;
            const PlantRealism& p = t.plant;
            constexpr double deg = 180.0 / 3.14159265358979323846;
            py::list links, bases, zeros, kp, gain, drift, tilt;
            for (std::size_t f = 0; f < 4; ++f) {
              links.append(py::make_tuple(t.link_scale[f][0], t.link_scale[f][1], t.link_scale[f][2]));
              bases.append(py::make_tuple(t.base_offset_mm[f].x(), t.base_offset_mm[f].y()));
              zeros.append(py::make_tuple(p.zero_offset_rad[f][0] * deg, p.zero_offset_rad[f][1] * deg,
                                          p.zero_offset_rad[f][2] * deg, p.zero_offset_rad[f][3] * deg));
              kp.append(p.servo_kp[f]);
              gain.append(p.tactile_gain[f]);
              drift.append(p.tactile_drift_n_per_s[f] * 10.0);
              tilt.append(p.tactile_tilt_rad[f] * deg);
            }
            py::dict d;
            d["profile"] = t.profile;
            d["link_scale"] = links;
            d["base_offset_mm"] = bases;
            d["joint_zero_offset_deg"] = zeros;
            d["tip_radius_mm"] = t.tip_radius_mm;
            d["tip_compliance_mm_per_n"] = t.tip_compliance_mm_per_n;
            d["servo_kp"] = kp;
            d["servo_lag_s"] = p.servo_lag_s;
            d["backlash_deg"] = p.backlash_rad * deg;
            d["joint_noise_deg"] = p.joint_noise_rad * deg;
            d["joint_quantum_deg"] = p.joint_quantum_rad * deg;
            d["link_collisions"] = p.link_collisions;
            d["tactile_gain"] = gain;
            d["tactile_drift_n_10s"] = drift;
            d["tactile_frame_error_deg"] = tilt;
            d["tactile_hysteresis_n"] = p.tactile_hysteresis_n;
            d["tactile_saturation_n"] = p.tactile_saturation_n;
            d["tactile_dead_zone_n"] = p.tactile_dead_zone_n;
            d["tactile_noise_n"] = p.tactile_noise_n;
            d["object_height_mm"] = t.object_height_mm;
            d["object_mass_g"] = t.object_mass_g;
            d["fingertip_friction"] = t.fingertip_friction;
            d["table_friction"] = t.table_friction;
            d["com_offset_mm"] = py::make_tuple(p.com_offset_mm.x(), p.com_offset_mm.y());
            return d;
          },
          "The values drawn for this trial within [realism] (never told to the controller).");
  m.def("run_trial", py::overload_cast<const TrialSpec&, const Config&>(&run_trial), py::arg("spec"),
        py::arg("config") = Config{}, py::call_guard<py::gil_scoped_release>(),
        "Runs one simulated trial (releases the GIL: trials may run in threads).");
  auto rows4 = [](const std::vector<std::array<double, 4>>& v) {
    py::array_t<double> a({static_cast<py::ssize_t>(v.size()), static_cast<py::ssize_t>(4)});
    auto w = a.mutable_unchecked<2>();
    for (std::size_t i = 0; i < v.size(); ++i)
      for (int j = 0; j < 4; ++j) w(static_cast<py::ssize_t>(i), j) = v[i][static_cast<std::size_t>(j)];
    return a;
  };
  py::class_<TrialRecording>(m, "TrialRecording",
                             "A playback of a trial: observer-camera frames at a reduced rate and size, tactile "
                             "and true forces over time (see sim/trial.h). Read the lists after the trial.")
      .def(py::init<>())
      .def_readwrite("frame_period_s", &TrialRecording::frame_period_s)
      .def_readwrite("frame_scale", &TrialRecording::frame_scale)
      .def_readwrite("max_frames", &TrialRecording::max_frames)
      .def_readwrite("force_period_s", &TrialRecording::force_period_s)
      .def_property_readonly(
          "sim_time_s", [](const TrialRecording& r) { return r.sim_time_s.load(); },
          "Simulated time so far (may be read while the trial runs).")
      .def_property_readonly("frame_t_s", [](const TrialRecording& r) { return r.frame_t_s; })
      .def_property_readonly("frames",
                             [](const TrialRecording& r) {
                               py::list l;
                               for (const cv::Mat& f : r.frames) l.append(image_to_numpy(f));
                               return l;
                             })
      .def_property_readonly("force_t_s", [](const TrialRecording& r) { return r.force_t_s; })
      .def_property_readonly("touch_n", [rows4](const TrialRecording& r) { return rows4(r.touch_n); })
      .def_property_readonly("true_force_n", [rows4](const TrialRecording& r) { return rows4(r.true_force_n); });
  m.def("run_trial", py::overload_cast<const TrialSpec&, const Config&, TrialRecording&>(&run_trial), py::arg("spec"),
        py::arg("config"), py::arg("recording"), py::call_guard<py::gil_scoped_release>(),
        "Runs one simulated trial, filling `recording` (the outcome is the same as without it).");
  m.def(
      "first_camera_frame",
      [](const TrialSpec& spec, const Config& cfg) {
        cv::Mat f;
        {
          py::gil_scoped_release release;
          f = first_camera_frame(spec, cfg);
        }
        return image_to_numpy(f);
      },
      py::arg("spec"), py::arg("config") = Config{},
      "The simulated camera's first view of a trial's scene (uint8 grey), before anything moves.");
  m.def(
      "detect_leds", [](const py::array& img) { return points_to_numpy(detect_leds(grey_view(img))); },
      py::arg("image"), "Bright-blob centroids of a grey image (px).");
  m.def(
      "find_object_seed", [](const py::array& img) { return find_object_seed(grey_view(img)); }, py::arg("image"),
      "A point inside the largest dark object not touching the border, or None.");
  m.def(
      "camera_profile_toml",
      [](const std::string& profile) {
        bool known = false;
        for (const char* p : kRealismProfiles) known = known || profile == p;
        if (!known)
          throw ConfigError("camera profile: expected \"ideal\", \"realistic\" or \"harsh\", got \"" + profile + "\"");
        Config c;
        apply_camera_profile(c.camera, profile);
        return c.to_toml();
      },
      py::arg("profile"), "A configuration (TOML) whose [camera] section is the named realism profile's camera.");
}

}  // namespace vgrasp::bind
