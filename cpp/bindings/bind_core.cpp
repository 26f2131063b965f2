// Errors and configuration.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>
#include <type_traits>

#include "core/config.h"
#include "core/config_table.h"
#include "core/errors.h"
#include "core/profiles.h"

namespace py = pybind11;

namespace vgrasp::bind {

namespace {
py::object toml_to_py(const toml::node& n);

// A table as a dict in the order of the TOML text (tomllib's order): the keys with plain
// values and arrays first, then the sub-tables, each group sorted as toml++ keeps them.
py::dict table_to_dict(const toml::table& t) {
  py::dict d;
  for (const bool tables : {false, true})
    for (const auto& [key, node] : t)
      if (node.is_table() == tables) d[py::str(std::string(key.str()))] = toml_to_py(node);
  return d;
}

py::object toml_to_py(const toml::node& n) {
  if (const auto* t = n.as_table()) return table_to_dict(*t);
  if (const auto* a = n.as_array()) {
    py::list l;
    for (const toml::node& e : *a) l.append(toml_to_py(e));
    return l;
  }
  if (const auto* v = n.as_integer()) return py::int_(v->get());
  if (const auto* v = n.as_floating_point()) return py::float_(v->get());
  if (const auto* v = n.as_boolean()) return py::bool_(v->get());
  if (const auto* v = n.as_string()) return py::str(v->get());
  throw Error("configuration: a value of a type the dict form does not have");
}

py::object field_to_py(const FieldValue& v) {
  switch (v.index()) {
    case 1:
      return py::bool_(std::get<bool>(v));
    case 2:
      return py::int_(std::get<int>(v));
    case 3:
      return py::float_(std::get<double>(v));
    case 4:
      return py::str(std::get<std::string>(v));
    default:
      return py::none();
  }
}

// A Python value as the key's value would be read from a file (bool before int: Python's
// True is an int). Anything else is refused with the key's name.
FieldValue py_to_field(const py::handle& v, const std::string& key) {
  if (v.is_none()) return std::monostate{};
  if (PyBool_Check(v.ptr())) return v.cast<bool>();
  if (PyLong_Check(v.ptr()) || (!PyFloat_Check(v.ptr()) && PyIndex_Check(v.ptr()))) {
    const long long i = v.cast<long long>();
    if (i < -2147483647LL || i > 2147483647LL) throw ConfigError(key + ": value out of range");
    return static_cast<int>(i);
  }
  if (PyFloat_Check(v.ptr())) return v.cast<double>();
  if (PyUnicode_Check(v.ptr())) return v.cast<std::string>();
  throw ConfigError(key + ": expected a number, true/false or a string, got a " +
                    std::string(py::str(py::type::handle_of(v).attr("__name__"))));
}

std::string field_doc(const FieldInfo& f) {
  auto num = [](double x) { return std::string(py::str(py::float_(x))); };
  switch (f.kind) {
    case FieldInfo::Real:
      return "number from " + num(f.lo) + " to " + num(f.hi);
    case FieldInfo::OptionalReal:
      return "number from " + num(f.lo) + " to " + num(f.hi) + ", or None (unset)";
    case FieldInfo::Integer:
      return "integer from " + num(f.lo) + " to " + num(f.hi);
    case FieldInfo::Boolean:
      return "True or False";
    case FieldInfo::Text:
      if (f.choices == "**") return "text";
      if (f.choices == "*") return "non-empty text";
      return "one of " + choices_display(f.choices);
  }
  return "";
}

// A getter of one key that returns its value as T (an unset optional as an empty one).
template <class S, class T>
auto typed_getter(const std::string& name) {
  return [name](const S& s) -> T {
    const FieldValue v = get_field(s, name);
    if constexpr (std::is_same_v<T, std::optional<double>>)
      return v.index() == 0 ? T() : T(std::get<double>(v));
    else
      return std::get<T>(v);
  };
}

// A section described by its table of fields: one property per key, read and written
// through the same table as the file, each assignment checked as the file's value is.
template <class S>
void bind_field_section(py::module_& m, const char* cls) {
  const std::string section = section_name<S>();
  py::class_<S> c(m, cls, ("[" + section + "] section: one attribute per key (docs/configuration.md).").c_str());
  c.def(py::init<>());
  for (const FieldInfo& f : section_fields<S>()) {
    const std::string name = f.name, key = section + "." + f.name;
    const std::string doc = "`" + key + "`: " + field_doc(f);
    auto setter = [name, key](S& s, const py::handle& v) { set_field(s, name, py_to_field(v, key)); };
    // The getter returns the key's own type, so that the stubs and help() show it.
    auto def = [&](auto getter) { c.def_property(name.c_str(), getter, setter, doc.c_str()); };
    switch (f.kind) {
      case FieldInfo::Real:
        def(typed_getter<S, double>(name));
        break;
      case FieldInfo::OptionalReal:
        def(typed_getter<S, std::optional<double>>(name));
        break;
      case FieldInfo::Integer:
        def(typed_getter<S, int>(name));
        break;
      case FieldInfo::Boolean:
        def(typed_getter<S, bool>(name));
        break;
      case FieldInfo::Text:
        def(typed_getter<S, std::string>(name));
        break;
    }
  }
  c.def(
      "to_dict",
      [](const S& s) {
        py::dict d;
        for (const FieldInfo& f : section_fields<S>()) d[py::str(f.name)] = field_to_py(get_field(s, f.name));
        return d;
      },
      "The section's keys and values (an unset optional is None).");
  c.def("__repr__", [cls](const S& s) {
    std::string r = std::string(cls) + "(";
    bool first = true;
    for (const FieldInfo& f : section_fields<S>()) {
      r += (first ? "" : ", ") + f.name + "=" + std::string(py::repr(field_to_py(get_field(s, f.name))));
      first = false;
    }
    return r + ")";
  });
}
}  // namespace

void bind_core(py::module_& m) {
  // Translators registered later are tried first, so the subclasses follow the root.
  auto& error = py::register_exception<Error>(m, "Error", PyExc_RuntimeError);
  py::register_exception<InputError>(m, "InputError", error.ptr());
  py::register_exception<ConfigError>(m, "ConfigError", error.ptr());

  py::class_<VisionConfig>(m, "VisionConfig", "[vision] section: segmentation and contour (pixels).")
      .def(py::init<>())
      .def_readwrite("flood_tolerance", &VisionConfig::flood_tolerance)
      .def_readwrite("flood_range", &VisionConfig::flood_range)
      .def_readwrite("connectivity", &VisionConfig::connectivity)
      .def_readwrite("median_size", &VisionConfig::median_size)
      .def_readwrite("min_area_px", &VisionConfig::min_area_px)
      .def_readwrite("smoothing_sigma_px", &VisionConfig::smoothing_sigma_px)
      .def_readwrite("band_px", &VisionConfig::band_px)
      .def_readwrite("sample_spacing_px", &VisionConfig::sample_spacing_px)
      .def_readwrite("normal_width_px", &VisionConfig::normal_width_px)
      .def_readwrite("fill_holes", &VisionConfig::fill_holes)
      .def_readwrite("seed_window_px", &VisionConfig::seed_window_px)
      .def_readwrite("edge_reach_px", &VisionConfig::edge_reach_px)
      .def_readwrite("working_size_px", &VisionConfig::working_size_px);
  py::class_<HandConfig>(m, "HandConfig", "[hand] section (per-finger overrides only through TOML or a dict).")
      .def(py::init<>())
      .def_readwrite("force_limit", &HandConfig::force_limit)
      .def_readwrite("range_scale", &HandConfig::range_scale)
      .def_readwrite("tip_radius_px", &HandConfig::tip_radius_px);
  py::class_<QualityConfig>(m, "QualityConfig", "[quality] section.")
      .def(py::init<>())
      .def_readwrite("eps", &QualityConfig::eps)
      .def_readwrite("force_model", &QualityConfig::force_model)
      .def_readwrite("fingertip_fit", &QualityConfig::fingertip_fit)
      .def_readwrite("fingertip_fit_tolerance_px", &QualityConfig::fingertip_fit_tolerance_px)
      .def_readwrite("friction", &QualityConfig::friction)
      .def_readwrite("require_force_closure", &QualityConfig::require_force_closure)
      .def_readonly("preset", &QualityConfig::preset)
      .def(
          "apply_preset", [](QualityConfig& q, const std::string& name) { apply_quality_preset(q, name); },
          py::arg("name"), "Resets the section to the preset \"default\" or \"paper\".");
  py::class_<GAConfig>(m, "GAConfig", "[ga] section.")
      .def(py::init<>())
      .def_readwrite("population", &GAConfig::population)
      .def_readwrite("generations", &GAConfig::generations)
      .def_readwrite("random_seed", &GAConfig::random_seed)
      .def_readwrite("rate_replication", &GAConfig::rate_replication)
      .def_readwrite("rate_crossover", &GAConfig::rate_crossover)
      .def_readwrite("rate_mutation", &GAConfig::rate_mutation)
      .def_readwrite("rate_interpolation", &GAConfig::rate_interpolation)
      .def_readwrite("rate_extrapolation", &GAConfig::rate_extrapolation)
      .def_readwrite("mutation_sigma", &GAConfig::mutation_sigma)
      .def_readwrite("mutation_sigma_final", &GAConfig::mutation_sigma_final)
      .def_readwrite("extrapolation_beta", &GAConfig::extrapolation_beta)
      .def_readwrite("elitism", &GAConfig::elitism)
      .def_readwrite("polish", &GAConfig::polish)
      .def_readwrite("init", &GAConfig::init)
      .def_readwrite("islands", &GAConfig::islands)
      .def_readwrite("migration_interval", &GAConfig::migration_interval)
      .def_readwrite("polish_elites", &GAConfig::polish_elites)
      .def_readwrite("elite_separation", &GAConfig::elite_separation)
      .def_readonly("preset", &GAConfig::preset)
      .def(
          "apply_preset", [](GAConfig& g, const std::string& name) { apply_ga_preset(g, name); }, py::arg("name"),
          "Resets the section to the preset \"default\" or \"paper\".");
  py::class_<ExhaustiveConfig>(m, "ExhaustiveConfig", "[exhaustive] section.")
      .def(py::init<>())
      .def_readwrite("samples", &ExhaustiveConfig::samples);
  py::class_<TrajectoryConfig>(m, "TrajectoryConfig", "[trajectory] section (pixels).")
      .def(py::init<>())
      .def_readwrite("approach_distance_px", &TrajectoryConfig::approach_distance_px)
      .def_readwrite("clearance_px", &TrajectoryConfig::clearance_px)
      .def_readwrite("points", &TrajectoryConfig::points);
  bind_field_section<SimulationConfig>(m, "SimulationConfig");
  bind_field_section<CameraConfig>(m, "CameraConfig");
  bind_field_section<ExecutionConfig>(m, "ExecutionConfig");
  bind_field_section<SceneConfig>(m, "SceneConfig");
  bind_field_section<DriverConfig>(m, "DriverConfig");
  bind_field_section<RealismConfig>(m, "RealismConfig");
  py::class_<Config>(m, "Config", "The whole configuration; sections as attributes. See docs/configuration.md.")
      .def(py::init<>())
      .def_readwrite("simulation", &Config::simulation)
      .def_readwrite("camera", &Config::camera)
      .def_readwrite("execution", &Config::execution)
      .def_readwrite("scene", &Config::scene)
      .def_readwrite("driver", &Config::driver)
      .def_readwrite("realism", &Config::realism)
      .def_readwrite("vision", &Config::vision)
      .def_readwrite("hand", &Config::hand)
      .def_readwrite("quality", &Config::quality)
      .def_readwrite("ga", &Config::ga)
      .def_readwrite("exhaustive", &Config::exhaustive)
      .def_readwrite("trajectory", &Config::trajectory)
      .def_static("from_toml", py::overload_cast<const std::string&, const std::string&>(&Config::from_toml_string),
                  py::arg("text"), py::arg("source") = "<string>",
                  "Parses TOML text; raises ConfigError naming the key.")
      .def_static("load", py::overload_cast<const std::string&>(&Config::from_toml_file), py::arg("path"),
                  "Reads a TOML file; raises ConfigError.")
      .def("to_toml", &Config::to_toml, "The whole effective configuration as TOML.")
      .def(
          "to_dict", [](const Config& c) { return table_to_dict(config_table(c)); },
          "The whole effective configuration as a dict of the TOML file's shape (what "
          "tomllib.loads(to_toml()) gives, without printing and parsing).")
      .def("validate", &Config::validate, "Raises ConfigError naming the first bad key.")
      .def("copy", [](const Config& c) { return Config(c); })
      .def("apply_profile", &apply_profile, py::arg("profile"),
           "Sets every realism-profile value ([realism], the camera's share) to the named profile's.");
  m.attr("FINGER_NAMES") = py::make_tuple(kFingerNames[0], kFingerNames[1], kFingerNames[2], kFingerNames[3]);
}

}  // namespace vgrasp::bind
