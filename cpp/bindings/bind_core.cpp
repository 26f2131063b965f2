// Errors and configuration.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <optional>
#include <tuple>
#include <type_traits>
#include <vector>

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

py::object field_to_py(const FieldValue& v, FieldInfo::Kind kind) {
  switch (v.index()) {
    case 1:
      return py::bool_(std::get<bool>(v));
    case 2:
      return py::int_(std::get<int>(v));
    case 6:
      return py::int_(std::get<long long>(v));
    case 3:
      return py::float_(std::get<double>(v));
    case 4:
      return py::str(std::get<std::string>(v));
    case 5: {
      const Polygon& poly = std::get<Polygon>(v);
      if (kind == FieldInfo::OptionalPoint) return py::make_tuple(poly.front().x(), poly.front().y());
      py::list l;
      for (const Vec2& p : poly) l.append(py::make_tuple(p.x(), p.y()));
      return std::move(l);
    }
    default:
      return py::none();
  }
}

Vec2 py_to_point(const py::handle& v, const std::string& key) {
  if (!py::isinstance<py::sequence>(v) || py::isinstance<py::str>(v) || py::len(v) != 2)
    throw ConfigError(key + ": expected a point [x, y], got " + std::string(py::repr(v)));
  const py::sequence seq = py::reinterpret_borrow<py::sequence>(v);
  try {
    return Vec2(seq[0].cast<double>(), seq[1].cast<double>());
  } catch (const py::cast_error&) {
    throw ConfigError(key + ": expected a point [x, y] of numbers, got " + std::string(py::repr(v)));
  }
}

// A Python value as the key's value would be read from a file (bool before int: Python's
// True is an int). Anything else is refused with the key's name.
FieldValue py_to_field(const py::handle& v, const FieldInfo& f, const std::string& key) {
  if (v.is_none()) return std::monostate{};
  if (f.kind == FieldInfo::OptionalPoint) return Polygon{py_to_point(v, key)};
  if (f.kind == FieldInfo::OptionalPolygon) {
    if (!py::isinstance<py::sequence>(v) || py::isinstance<py::str>(v))
      throw ConfigError(key + ": expected a list of points [[x, y], ...], got " + std::string(py::repr(v)));
    Polygon poly;
    for (const py::handle p : v) poly.push_back(py_to_point(p, key));
    return poly;
  }
  if (PyBool_Check(v.ptr())) return v.cast<bool>();
  if (PyLong_Check(v.ptr()) || (!PyFloat_Check(v.ptr()) && PyIndex_Check(v.ptr()))) {
    int overflow = 0;
    const py::object index = py::reinterpret_steal<py::object>(PyNumber_Index(v.ptr()));
    const long long i = index ? PyLong_AsLongLongAndOverflow(index.ptr(), &overflow) : -1;
    if (!index || (i == -1 && PyErr_Occurred())) {  // an __index__ that raises
      PyErr_Clear();
      throw ConfigError(key + ": expected an integer, got a " +
                        std::string(py::str(py::type::handle_of(v).attr("__name__"))) + " whose __index__ fails");
    }
    if (overflow != 0) throw ConfigError(key + ": value out of range");
    if (i >= -2147483647LL && i <= 2147483647LL) return static_cast<int>(i);
    return i;
  }
  if (PyFloat_Check(v.ptr())) return v.cast<double>();
  if (PyUnicode_Check(v.ptr())) return v.cast<std::string>();
  throw ConfigError(key + ": expected a number, true/false or a string, got a " +
                    std::string(py::str(py::type::handle_of(v).attr("__name__"))));
}

// "number from 0 to 20 (mm): the planner keeps ..." for help() and the stubs.
std::string field_doc(const FieldInfo& f) {
  static const char* const kTypes[] = {"number",        "number", "integer",      "integer",
                                       "True or False", "text",   "point (x, y)", "list of points [(x, y), ...]"};
  auto num = [](double x) { return std::string(py::str(py::float_(x))); };
  const bool numeric = f.kind == FieldInfo::Real || f.kind == FieldInfo::OptionalReal || f.kind == FieldInfo::Integer;
  std::string type = std::string(f.odd ? "odd " : "") + kTypes[f.kind];
  if (numeric) {
    const std::string lo = (f.lo_open ? "more than " : "") + num(f.lo);
    type += std::isfinite(f.hi) ? " from " + lo + " to " + num(f.hi) : " of at least " + lo;
  }
  if (f.zero_off) type += ", or 0 (off)";
  if (f.kind == FieldInfo::UInteger) type += " from 0 to 2**63 - 1";
  if (f.choices == "*") type = "non-empty text";
  if (!f.choices.empty() && f.choices != "*" && f.choices != "**") type = "one of " + choices_display(f.choices);
  const bool optional =
      f.kind == FieldInfo::OptionalReal || f.kind == FieldInfo::OptionalPoint || f.kind == FieldInfo::OptionalPolygon;
  if (optional) type += ", or None (unset)";
  return type + (f.unit.empty() ? "" : " (" + f.unit + ")") + ": " + f.doc;
}

using Point = std::tuple<double, double>;

// One finger's table inside [hand] ([hand.thumb], ...), seen through the hand that holds it.
struct FingerView {
  HandConfig* hand;
  std::size_t index;
};

// How a bound class reaches its section and the section's name in messages: the object
// itself, or a finger through its hand.
template <class S>
struct SectionItself {
  using Section = S;
  static S& section(S& s) { return s; }
  static std::string name(const S&) { return section_name<S>(); }
};
struct FingerOfHand {
  using Section = FingerConfig;
  static FingerConfig& section(FingerView& v) { return v.hand->fingers[v.index]; }
  static std::string name(const FingerView& v) { return std::string("hand.") + kFingerNames[v.index]; }
};

// A getter of one key that returns its value as T (an unset optional as an empty one), so
// that the stubs and help() show the key's own type.
template <class Access, class T, class Py>
auto typed_getter(const std::string& field) {
  return [field](Py& owner) -> T {
    const FieldValue v = get_field(Access::section(owner), field, Access::name(owner).c_str());
    if constexpr (std::is_same_v<T, std::optional<double>>) {
      return v.index() == 0 ? T() : T(std::get<double>(v));
    } else if constexpr (std::is_same_v<T, std::optional<Point>>) {
      if (v.index() == 0) return T();
      const Vec2& p = std::get<Polygon>(v).front();
      return Point(p.x(), p.y());
    } else if constexpr (std::is_same_v<T, std::optional<std::vector<Point>>>) {
      if (v.index() == 0) return T();
      std::vector<Point> out;
      for (const Vec2& p : std::get<Polygon>(v)) out.emplace_back(p.x(), p.y());
      return out;
    } else {
      return std::get<T>(v);
    }
  };
}

// The Python attributes of one section, from its table of fields: each read and written
// through the same table as the file, each assignment checked as the file's value is; and
// to_dict() and repr(). `doc_section` names the section in the docstrings.
template <class Access, class Py>
void bind_fields(py::class_<Py>& c, const std::string& cls, const std::string& doc_section) {
  using S = typename Access::Section;
  for (const FieldInfo& f : section_fields<S>()) {
    const std::string name = f.name;
    const std::string doc = "`" + doc_section + "." + name + "`: " + field_doc(f);
    auto setter = [name, f](Py& owner, const py::handle& v) {
      const std::string sec = Access::name(owner);
      set_field(Access::section(owner), name, py_to_field(v, f, sec + "." + name), sec.c_str());
    };
    auto def = [&](auto getter) {
      if (f.preset)
        c.def_property_readonly(name.c_str(), getter, (doc + " Read-only: apply_preset() sets it.").c_str());
      else
        c.def_property(name.c_str(), getter, setter, doc.c_str());
    };
    switch (f.kind) {
      case FieldInfo::Real:
        def(typed_getter<Access, double, Py>(name));
        break;
      case FieldInfo::OptionalReal:
        def(typed_getter<Access, std::optional<double>, Py>(name));
        break;
      case FieldInfo::Integer:
        def(typed_getter<Access, int, Py>(name));
        break;
      case FieldInfo::UInteger:
        def(typed_getter<Access, long long, Py>(name));
        break;
      case FieldInfo::Boolean:
        def(typed_getter<Access, bool, Py>(name));
        break;
      case FieldInfo::Text:
        def(typed_getter<Access, std::string, Py>(name));
        break;
      case FieldInfo::OptionalPoint:
        def(typed_getter<Access, std::optional<Point>, Py>(name));
        break;
      case FieldInfo::OptionalPolygon:
        def(typed_getter<Access, std::optional<std::vector<Point>>, Py>(name));
        break;
    }
  }
  c.def(
      "to_dict",
      [](Py& owner) {
        const std::string sec = Access::name(owner);
        py::dict d;
        for (const FieldInfo& f : section_fields<S>())
          d[py::str(f.name)] = field_to_py(get_field(Access::section(owner), f.name, sec.c_str()), f.kind);
        return d;
      },
      "The section's keys and values (an unset optional is None).");
  c.def("__repr__", [cls](Py& owner) {
    const std::string sec = Access::name(owner);
    std::string r = cls + "(";
    bool first = true;
    for (const FieldInfo& f : section_fields<S>()) {
      const FieldValue v = get_field(Access::section(owner), f.name, sec.c_str());
      r += (first ? "" : ", ") + f.name + "=" + std::string(py::repr(field_to_py(v, f.kind)));
      first = false;
    }
    return r + ")";
  });
}

// A section described by its table of fields, as a Python class of that name.
template <class S>
py::class_<S> bind_field_section(py::module_& m, const char* cls) {
  const std::string section = section_name<S>();
  py::class_<S> c(m, cls, ("[" + section + "] section: one attribute per key (docs/configuration.md).").c_str());
  c.def(py::init<>());
  bind_fields<SectionItself<S>>(c, cls, section);
  return c;
}

// [hand], with its four finger tables as attributes (cfg.hand.thumb.start_px = (320, 400)).
void bind_hand(py::module_& m) {
  py::class_<FingerView> finger(m, "FingerConfig",
                                "[hand.thumb], [hand.index], [hand.middle], [hand.ring]: one finger's overrides of "
                                "the default hand (docs/configuration.md); HandConfig's attributes of those names.");
  bind_fields<FingerOfHand>(finger, "FingerConfig", "hand.<finger>");
  py::class_<HandConfig> hand = bind_field_section<HandConfig>(m, "HandConfig");
  for (std::size_t i = 0; i < 4; ++i)
    hand.def_property_readonly(kFingerNames[i],
                               py::cpp_function(
                                   [i](HandConfig& h) {
                                     return FingerView{&h, i};
                                   },
                                   py::keep_alive<0, 1>()),
                               ("[hand." + std::string(kFingerNames[i]) + "]: this finger's overrides.").c_str());
}
}  // namespace

void bind_core(py::module_& m) {
  // Translators registered later are tried first, so the subclasses follow the root.
  auto& error = py::register_exception<Error>(m, "Error", PyExc_RuntimeError);
  py::register_exception<InputError>(m, "InputError", error.ptr());
  py::register_exception<ConfigError>(m, "ConfigError", error.ptr());

  bind_field_section<VisionConfig>(m, "VisionConfig");
  bind_hand(m);
  bind_field_section<QualityConfig>(m, "QualityConfig")
      .def(
          "apply_preset", [](QualityConfig& q, const std::string& name) { apply_quality_preset(q, name); },
          py::arg("name"), "Resets the section to the preset \"default\" or \"paper\".");
  bind_field_section<GAConfig>(m, "GAConfig")
      .def(
          "apply_preset", [](GAConfig& g, const std::string& name) { apply_ga_preset(g, name); }, py::arg("name"),
          "Resets the section to the preset \"default\" or \"paper\".");
  bind_field_section<ExhaustiveConfig>(m, "ExhaustiveConfig");
  bind_field_section<TrajectoryConfig>(m, "TrajectoryConfig");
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
  m.def(
      "config_sections",
      [] {
        std::vector<std::string> names;
        for (const char* n : kSectionNames) {
          names.push_back(n);
          if (std::string(n) == "hand") names.push_back("hand.finger");
        }
        return names;
      },
      "The configuration's sections in the file's order; \"hand.finger\" stands for [hand.thumb] ... [hand.ring].");
  m.def(
      "config_fields",
      [](const std::string& section) {
        static const char* kKinds[] = {"number", "optional number", "integer",         "unsigned integer", "boolean",
                                       "text",   "optional point",  "optional polygon"};
        py::list out;
        for (const FieldInfo& f : section_fields(section)) {
          py::dict d;
          d["name"] = f.name;
          d["kind"] = kKinds[f.kind];
          d["unit"] = f.unit;
          d["lo"] = f.lo;
          d["hi"] = f.hi;
          d["lo_open"] = f.lo_open;
          d["odd"] = f.odd;
          d["zero_off"] = f.zero_off;
          d["choices"] = f.choices.empty() ? py::list() : py::list(py::str(f.choices).attr("split")("|"));
          d["preset"] = f.preset;
          d["doc"] = f.doc;
          d["source"] = f.source;
          out.append(d);
        }
        return out;
      },
      py::arg("section"),
      "The description of every key of a section, in the file's order: name, kind, unit, bounds (lo, hi, "
      "lo_open), odd, zero_off, choices, preset, doc and source (docs/configuration.md is made from it).");
  m.attr("FINGER_NAMES") = py::make_tuple(kFingerNames[0], kFingerNames[1], kFingerNames[2], kFingerNames[3]);
}

}  // namespace vgrasp::bind
