#define TOML_HEADER_ONLY 1
#define TOML_EXCEPTIONS 1
#include "core/config.h"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <map>
#include <sstream>
#include <string_view>
#include <vector>

#include "core/config_fields.h"
#include "core/config_table.h"
#include "core/errors.h"
#include "core/profiles.h"

namespace vgrasp {

const std::array<const char*, 4> kFingerNames = {"thumb", "index", "middle", "ring"};

ConfigError bad_random_seed(const std::string& got) {
  return ConfigError("ga.random_seed: expected an integer from 0 to 2^63 - 1, got " + got);
}

namespace {

[[noreturn]] void fail(const std::string& key, const std::string& what) { throw ConfigError(key + ": " + what); }

std::string type_name(const toml::node& n) {
  // Indexed by toml::node_type: none, table, array, string, integer, floating_point, boolean,
  // date, time, date_time.
  static const char* const kNames[] = {"nothing", "a table",   "an array",       "a string",       "an integer",
                                       "a float", "a boolean", "a date or time", "a date or time", "a date or time"};
  const auto i = static_cast<std::size_t>(n.type());
  return i < std::size(kNames) ? kNames[i] : "a date or time";
}

double as_number(const toml::node& n, const std::string& key) {
  if (auto v = n.as_integer()) return static_cast<double>(v->get());
  if (auto v = n.as_floating_point()) {
    const double d = v->get();
    if (!std::isfinite(d)) fail(key, "expected a finite number, got " + std::to_string(d));
    return d;
  }
  fail(key, "expected a number, got " + type_name(n));
}

long long as_int(const toml::node& n, const std::string& key) {
  if (auto v = n.as_integer()) return v->get();
  fail(key, "expected an integer, got " + type_name(n));
}

bool as_bool(const toml::node& n, const std::string& key) {
  if (auto v = n.as_boolean()) return v->get();
  fail(key, "expected true or false, got " + type_name(n));
}

std::string as_string(const toml::node& n, const std::string& key) {
  if (auto v = n.as_string()) return v->get();
  fail(key, "expected a string, got " + type_name(n));
}

Vec2 as_point(const toml::node& n, const std::string& key) {
  const toml::array* a = n.as_array();
  if (!a || a->size() != 2)
    fail(key, "expected a point [x, y], got " + (a ? "an array of " + std::to_string(a->size()) : type_name(n)));
  return Vec2(as_number(*a->get(0), key + "[0]"), as_number(*a->get(1), key + "[1]"));
}

Polygon as_polygon(const toml::node& n, const std::string& key) {
  const toml::array* a = n.as_array();
  if (!a) fail(key, "expected an array of points [[x, y], ...], got " + type_name(n));
  Polygon poly;
  for (std::size_t i = 0; i < a->size(); ++i) poly.push_back(as_point(*a->get(i), key + "[" + std::to_string(i) + "]"));
  return poly;
}

/// Walks one table: every key must have a handler, else it is unknown.
using Handler = std::function<void(const toml::node&, const std::string&)>;
void read_table(const toml::table& t, const std::string& prefix, const std::map<std::string, Handler>& handlers) {
  for (auto&& [k, v] : t) {
    const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    auto it = handlers.find(std::string(k.str()));
    if (it == handlers.end()) {
      std::string known;
      for (auto& h : handlers) known += (known.empty() ? "" : ", ") + h.first;
      fail(key, "unknown key (known here: " + known + ")");
    }
    it->second(v, key);
  }
}

const toml::table& as_table(const toml::node& n, const std::string& key) {
  const toml::table* t = n.as_table();
  if (!t) fail(key, "expected a table, got " + type_name(n));
  return *t;
}

/// The shortest text that reads back as the same double, without an exponent below 1e17
/// ("0.0001", "100000", not 17 digits of them).
std::string num_str(double v) {
  auto text = [v](int digits) {
    std::ostringstream os;
    os.precision(digits);
    os << v;
    return os.str();
  };
  if (!std::isfinite(v) || v == 0) return text(1);
  const int integer_digits = static_cast<int>(std::floor(std::log10(std::abs(v)))) + 1;
  for (int digits = 1; digits < 17; ++digits)
    if (std::strtod(text(digits).c_str(), nullptr) == v)  // strtod: no exception for a subnormal
      return text(std::min(17, std::max(digits, integer_digits)));
  return text(17);
}

// The sections' field tables (config_fields.cpp) drive everything below.
using config_detail::const_fields;
using config_detail::Field;
using config_detail::fields_of;

/// "from 0 to 20", "more than 0 and at most 1", "at least 1", "more than 0".
std::string bounds_text(const Field& f) {
  const bool upper = std::isfinite(f.hi);
  std::string s = f.lo_open ? "more than " + num_str(f.lo) : (upper ? "from " : "at least ") + num_str(f.lo);
  if (upper) s += (f.lo_open ? " and at most " : " to ") + num_str(f.hi);
  return s;
}

/// Whether `v` is one of the '|'-separated `choices` (no allocation: validate() is frequent).
bool one_of(std::string_view choices, std::string_view v) {
  if (v.empty()) return false;
  for (std::size_t start = 0; start <= choices.size();) {
    const std::size_t bar = std::min(choices.find('|', start), choices.size());
    if (choices.substr(start, bar - start) == v) return true;
    start = bar + 1;
  }
  return false;
}

void check_point(const Vec2& p, const std::string& key) {
  if (!(std::isfinite(p.x()) && std::isfinite(p.y()) && std::abs(p.x()) <= 1e7 && std::abs(p.y()) <= 1e7))
    fail(key, "expected finite coordinates within +-1e7 px, got [" + num_str(p.x()) + ", " + num_str(p.y()) + "]");
}

/// Checks one key's value against its description; throws ConfigError naming section.key.
void check_field(const std::string& section, const Field& f) {
  // The key and the message are made only for a value that fails: validate() runs on every
  // Planner and trial, over every key.
  auto key = [&] { return section + "." + f.name; };
  auto check_real = [&](double v) {
    const bool ok = std::isfinite(v) && (f.lo_open ? v > f.lo : v >= f.lo) && v <= f.hi;
    if (!ok) fail(key(), "expected a number " + bounds_text(f) + ", got " + num_str(v));
  };
  switch (f.kind) {
    case FieldInfo::Real:
      check_real(*static_cast<const double*>(f.ptr));
      break;
    case FieldInfo::OptionalReal:
      if (const auto& o = *static_cast<const std::optional<double>*>(f.ptr)) check_real(*o);
      break;
    case FieldInfo::Integer: {
      const int v = *static_cast<const int*>(f.ptr);
      auto got = [v] { return ", got " + std::to_string(v); };
      if (*f.choices) {
        if (!(one_of(f.choices, std::to_string(v))))
          fail(key(), "expected one of " + choices_display(f.choices) + got());
      } else if (f.zero_off) {
        if (!(v == 0 || (v >= f.lo && v <= f.hi)))
          fail(key(), "expected 0 (off) or " + num_str(f.lo) + ".." + num_str(f.hi) + " " + f.unit + got());
      } else {
        if (!(v >= f.lo && v <= f.hi && (!f.odd || v % 2 != 0)))
          fail(key(), std::string("expected ") + (f.odd ? "an odd integer " : "an integer ") + bounds_text(f) + got());
      }
      break;
    }
    case FieldInfo::UInteger: {
      const unsigned long long v = *static_cast<const unsigned long long*>(f.ptr);
      if (!(v <= kMaxRandomSeed)) fail(key(), "expected at most 2^63 - 1 (a TOML integer), got " + std::to_string(v));
      break;
    }
    case FieldInfo::Boolean:
      break;
    case FieldInfo::Text: {
      const std::string& v = *static_cast<const std::string*>(f.ptr);
      const std::string_view choices = f.choices;
      if (choices == "**") break;  // any text
      if (choices == "*") {        // any non-empty text
        if (v.empty()) fail(key(), "expected a non-empty string");
      } else if (!one_of(f.choices, v)) {
        fail(key(), "expected one of " + choices_display(f.choices) + ", got \"" + v + "\"");
      }
      break;
    }
    case FieldInfo::OptionalPoint:
      if (const auto& o = *static_cast<const std::optional<Vec2>*>(f.ptr)) check_point(*o, key());
      break;
    case FieldInfo::OptionalPolygon:
      if (const auto& o = *static_cast<const std::optional<Polygon>*>(f.ptr)) {
        if (!(o->size() >= 3)) fail(key(), "expected at least 3 points, got " + std::to_string(o->size()));
        for (const Vec2& p : *o) check_point(p, key());
        if (!(std::abs(signed_area(*o)) > 1e-9)) fail(key(), "the polygon encloses no area");
      }
      break;
  }
}

void check_fields(const std::string& section, const std::vector<Field>& fields) {
  for (const Field& f : fields) check_field(section, f);
}

/// Reads one key's value from the file into the section (types here, values in check_field).
void read_field(const Field& f, const toml::node& n, const std::string& key) {
  switch (f.kind) {
    case FieldInfo::Real:
      *static_cast<double*>(f.ptr) = as_number(n, key);
      break;
    case FieldInfo::OptionalReal:
      *static_cast<std::optional<double>*>(f.ptr) = as_number(n, key);
      break;
    case FieldInfo::Integer: {
      const long long v = as_int(n, key);
      if (v < -2147483647LL || v > 2147483647LL) fail(key, "value out of range");
      *static_cast<int*>(f.ptr) = static_cast<int>(v);
      break;
    }
    case FieldInfo::UInteger: {
      const long long v = as_int(n, key);
      if (v < 0) fail(key, "expected a non-negative integer, got " + std::to_string(v));
      *static_cast<unsigned long long*>(f.ptr) = static_cast<unsigned long long>(v);
      break;
    }
    case FieldInfo::Boolean:
      *static_cast<bool*>(f.ptr) = as_bool(n, key);
      break;
    case FieldInfo::Text:
      if (!f.preset) *static_cast<std::string*>(f.ptr) = as_string(n, key);  // a preset was applied first
      break;
    case FieldInfo::OptionalPoint:
      *static_cast<std::optional<Vec2>*>(f.ptr) = as_point(n, key);
      break;
    case FieldInfo::OptionalPolygon:
      *static_cast<std::optional<Polygon>*>(f.ptr) = as_polygon(n, key);
      break;
  }
}

// A section's preset (its `preset` key) is applied before the section's other keys.
void apply_section_preset(QualityConfig& q, const std::string& name, const std::string& key) {
  apply_quality_preset(q, name, key);
}
void apply_section_preset(GAConfig& g, const std::string& name, const std::string& key) {
  apply_ga_preset(g, name, key);
}
template <class Section>
void apply_section_preset(Section&, const std::string&, const std::string& key) {
  fail(key, "this section has no presets");  // unreachable: only sections with a preset key get here
}

/// The handler of one section's table: its preset first, then every key through the table;
/// `sub` adds the handlers of sub-tables ([hand]'s fingers).
template <class Section>
Handler section_reader(Section& s, std::map<std::string, Handler> sub = {}) {
  return [&s, sub](const toml::node& n, const std::string& k) {
    const toml::table& t = as_table(n, k);
    std::map<std::string, Handler> hs = sub;
    for (const Field& f : fields_of(s)) {
      if (f.preset)
        if (const toml::node* p = t.get(f.name))
          apply_section_preset(s, as_string(*p, k + "." + f.name), k + "." + f.name);
    }
    for (const Field& f : fields_of(s))  // the preset may have replaced the section: fields anew
      hs[f.name] = [f](const toml::node& n2, const std::string& k2) { read_field(f, n2, k2); };
    read_table(t, k, hs);
  };
}

toml::table fields_to_toml(const std::vector<Field>& fields) {
  auto point = [](const Vec2& p) { return toml::array{p.x(), p.y()}; };
  toml::table t;
  for (const Field& f : fields) {
    switch (f.kind) {
      case FieldInfo::Real:
        t.insert(f.name, *static_cast<const double*>(f.ptr));
        break;
      case FieldInfo::OptionalReal:
        if (const auto& o = *static_cast<const std::optional<double>*>(f.ptr)) t.insert(f.name, *o);
        break;
      case FieldInfo::Integer:
        t.insert(f.name, *static_cast<const int*>(f.ptr));
        break;
      case FieldInfo::UInteger:
        t.insert(f.name, static_cast<int64_t>(*static_cast<const unsigned long long*>(f.ptr)));
        break;
      case FieldInfo::Boolean:
        t.insert(f.name, *static_cast<const bool*>(f.ptr));
        break;
      case FieldInfo::Text:
        t.insert(f.name, *static_cast<const std::string*>(f.ptr));
        break;
      case FieldInfo::OptionalPoint:
        if (const auto& o = *static_cast<const std::optional<Vec2>*>(f.ptr)) t.insert(f.name, point(*o));
        break;
      case FieldInfo::OptionalPolygon:
        if (const auto& o = *static_cast<const std::optional<Polygon>*>(f.ptr)) {
          toml::array a;
          for (const Vec2& p : *o) a.push_back(point(p));
          t.insert(f.name, a);
        }
        break;
    }
  }
  return t;
}

FieldInfo info_of(const Field& f) {
  FieldInfo i{f.kind, f.name, f.lo, f.hi, f.choices, f.unit, f.doc, f.source};
  i.lo_open = f.lo_open;
  i.odd = f.odd;
  i.zero_off = f.zero_off;
  i.preset = f.preset;
  return i;
}

FieldValue value_of(const Field& f) {
  switch (f.kind) {
    case FieldInfo::Real:
      return *static_cast<const double*>(f.ptr);
    case FieldInfo::OptionalReal: {
      const auto& o = *static_cast<const std::optional<double>*>(f.ptr);
      return o ? FieldValue(*o) : FieldValue(std::monostate{});
    }
    case FieldInfo::Integer:
      return *static_cast<const int*>(f.ptr);
    case FieldInfo::UInteger:
      return static_cast<long long>(*static_cast<const unsigned long long*>(f.ptr));
    case FieldInfo::Boolean:
      return *static_cast<const bool*>(f.ptr);
    case FieldInfo::Text:
      return *static_cast<const std::string*>(f.ptr);
    case FieldInfo::OptionalPoint: {
      const auto& o = *static_cast<const std::optional<Vec2>*>(f.ptr);
      return o ? FieldValue(Polygon{*o}) : FieldValue(std::monostate{});
    }
    case FieldInfo::OptionalPolygon: {
      const auto& o = *static_cast<const std::optional<Polygon>*>(f.ptr);
      return o ? FieldValue(*o) : FieldValue(std::monostate{});
    }
  }
  return std::monostate{};
}

std::string value_type_name(const FieldValue& v) {
  switch (v.index()) {
    case 0:
      return "nothing";
    case 1:
      return "a boolean";
    case 2:
      return "an integer";
    case 3:
      return "a number";
    case 4:
      return "text";
    case 5:
      return "a list of " + std::to_string(std::get<Polygon>(v).size()) + " points";
    default:
      return "an integer";
  }
}

/// Writes `v` into the field (the section's copy), checking its type as the file's reader does.
void write_field(const Field& f, const FieldValue& v, const std::string& key) {
  auto wrong = [&](const char* expected) {
    fail(key, std::string("expected ") + expected + ", got " + value_type_name(v));
  };
  const double* d = std::get_if<double>(&v);
  std::optional<long long> i;  // an integer of either width
  if (const int* small = std::get_if<int>(&v)) i = *small;
  if (const long long* big = std::get_if<long long>(&v)) i = *big;
  const Polygon* poly = std::get_if<Polygon>(&v);
  const bool unset = v.index() == 0;
  switch (f.kind) {
    case FieldInfo::Real:
      if (!d && !i) wrong("a number");
      *static_cast<double*>(f.ptr) = d ? *d : static_cast<double>(*i);
      break;
    case FieldInfo::OptionalReal:
      if (!d && !i && !unset) wrong("a number or None");
      if (unset)
        static_cast<std::optional<double>*>(f.ptr)->reset();
      else
        *static_cast<std::optional<double>*>(f.ptr) = d ? *d : static_cast<double>(*i);
      break;
    case FieldInfo::Integer:
      if (!i) wrong("an integer");
      if (*i < -2147483647LL || *i > 2147483647LL) fail(key, "value out of range");
      *static_cast<int*>(f.ptr) = static_cast<int>(*i);
      break;
    case FieldInfo::UInteger:
      if (!i) wrong("an integer");
      if (*i < 0) fail(key, "expected a non-negative integer, got " + std::to_string(*i));
      *static_cast<unsigned long long*>(f.ptr) = static_cast<unsigned long long>(*i);
      break;
    case FieldInfo::Boolean:
      if (!std::holds_alternative<bool>(v)) wrong("true or false");
      *static_cast<bool*>(f.ptr) = std::get<bool>(v);
      break;
    case FieldInfo::Text:
      if (!std::holds_alternative<std::string>(v)) wrong("a string");
      if (f.preset) fail(key, "a preset's name: apply the preset instead (apply_preset)");
      *static_cast<std::string*>(f.ptr) = std::get<std::string>(v);
      break;
    case FieldInfo::OptionalPoint:
      if (!unset && !(poly && poly->size() == 1)) wrong("a point [x, y] or None");
      if (unset)
        static_cast<std::optional<Vec2>*>(f.ptr)->reset();
      else
        *static_cast<std::optional<Vec2>*>(f.ptr) = poly->front();
      break;
    case FieldInfo::OptionalPolygon:
      if (!unset && !poly) wrong("a list of points [[x, y], ...] or None");
      if (unset)
        static_cast<std::optional<Polygon>*>(f.ptr)->reset();
      else
        *static_cast<std::optional<Polygon>*>(f.ptr) = *poly;
      break;
  }
}

const Field& find_field(const std::vector<Field>& fields, const std::string& section, const std::string& name) {
  for (const Field& f : fields)
    if (name == f.name) return f;
  throw ConfigError(section + "." + name + ": unknown key");
}

/// Calls fn(section name, fields) for every section of `c` in the file's order ([hand]'s
/// finger tables right after it).
template <class C, class Fn>
void for_each_section(C& c, Fn fn) {
  fn(std::string("vision"), const_fields(c.vision));
  fn(std::string("hand"), const_fields(c.hand));
  for (std::size_t i = 0; i < 4; ++i) fn(std::string("hand.") + kFingerNames[i], const_fields(c.hand.fingers[i]));
  fn(std::string("quality"), const_fields(c.quality));
  fn(std::string("ga"), const_fields(c.ga));
  fn(std::string("exhaustive"), const_fields(c.exhaustive));
  fn(std::string("trajectory"), const_fields(c.trajectory));
  fn(std::string("simulation"), const_fields(c.simulation));
  fn(std::string("camera"), const_fields(c.camera));
  fn(std::string("execution"), const_fields(c.execution));
  fn(std::string("scene"), const_fields(c.scene));
  fn(std::string("driver"), const_fields(c.driver));
  fn(std::string("realism"), const_fields(c.realism));
}

/// The rules between keys, which no single key's description can hold.
void validate_rules(const Config& c) {
  const GAConfig& ga = c.ga;
  if (!(static_cast<double>(ga.population) * (ga.generations + 1.0) <= 1e8))
    fail("ga.population", "population x (generations + 1) may be at most 1e8 evaluations, got " +
                              std::to_string(ga.population) + " x " + std::to_string(ga.generations + 1));
  if (!(ga.population >= 2))
    fail("ga.population", "expected 2..1000000 individuals, got " + std::to_string(ga.population));
  if (!(ga.rate_replication + ga.rate_crossover + ga.rate_mutation + ga.rate_interpolation + ga.rate_extrapolation > 0))
    fail("ga.rate_*", "at least one operator rate must be positive");
  if (!(ga.islands <= ga.population / 2))
    fail("ga.islands",
         "expected 1 .. population / 2 islands (each of at least 2 individuals), got " + std::to_string(ga.islands));

  const RealismConfig& r = c.realism;
  if (!(r.object_height_min_mm <= r.object_height_max_mm))
    fail("realism.object_height_min_mm", "expected at most realism.object_height_max_mm (" +
                                             num_str(r.object_height_max_mm) + "), got " +
                                             num_str(r.object_height_min_mm));
  if (!(r.object_height_max_mm == 0 || r.object_height_min_mm >= 1))
    fail("realism.object_height_min_mm",
         "expected at least 1 mm when heights are drawn, got " + num_str(r.object_height_min_mm));
  if (!(r.table_friction_min <= r.table_friction_max))
    fail("realism.table_friction_min", "expected at most realism.table_friction_max (" + num_str(r.table_friction_max) +
                                           "), got " + num_str(r.table_friction_min));
  if (!(r.table_friction_max == 0 || r.table_friction_min > 0))
    fail("realism.table_friction_min",
         "expected more than 0 when frictions are drawn, got " + num_str(r.table_friction_min));
  if (!(r.fingertip_friction_min <= r.fingertip_friction_max))
    fail("realism.fingertip_friction_min", "expected at most realism.fingertip_friction_max (" +
                                               num_str(r.fingertip_friction_max) + "), got " +
                                               num_str(r.fingertip_friction_min));
  if (!(r.fingertip_friction_max == 0 || r.fingertip_friction_min > 0))
    fail("realism.fingertip_friction_min",
         "expected more than 0 when frictions are drawn, got " + num_str(r.fingertip_friction_min));

  const DriverConfig& driver = c.driver;
  {
    // "sim" or udp://HOST:PORT with a port 1..65534 (the camera channel takes PORT+1).
    const std::string& d = driver.driver;
    bool ok = d == "sim";
    if (!ok && d.rfind("udp://", 0) == 0) {
      const auto colon = d.rfind(':');
      const std::string host = d.substr(6, colon == std::string::npos || colon < 6 ? 0 : colon - 6);
      const std::string port = colon == std::string::npos || colon < 6 ? "" : d.substr(colon + 1);
      ok = !host.empty() && !port.empty() && port.size() <= 5 &&
           port.find_first_not_of("0123456789") == std::string::npos && std::stoi(port) >= 1 &&
           std::stoi(port) <= 65534;
    }
    if (!ok) fail("driver.driver", "expected \"sim\" or \"udp://HOST:PORT\" (PORT 1..65534), got \"" + d + "\"");
  }
  if (!(driver.force_clamp_n <= driver.force_limit_n))
    fail("driver.force_clamp_n", "expected at most driver.force_limit_n (" + num_str(driver.force_limit_n) + "), got " +
                                     num_str(driver.force_clamp_n));
  if (!(driver.force_filter_n <= driver.force_filter_m))
    fail("driver.force_filter_n", "expected at most driver.force_filter_m (" + std::to_string(driver.force_filter_m) +
                                      "), got " + std::to_string(driver.force_filter_n));
  if (!(driver.lift_min_mm <= driver.lift_max_mm))
    fail("driver.lift_min_mm", "expected at most driver.lift_max_mm (" + num_str(driver.lift_max_mm) + "), got " +
                                   num_str(driver.lift_min_mm));
  if (!(c.execution.lift_mm <= driver.lift_max_mm))
    fail("driver.lift_max_mm", "expected at least execution.lift_mm (" + num_str(c.execution.lift_mm) + "), got " +
                                   num_str(driver.lift_max_mm));
  if (!(driver.link_timeout_ms >= driver.period_ms))
    fail("driver.link_timeout_ms", "expected at least one period (driver.period_ms = " + num_str(driver.period_ms) +
                                       "), got " + num_str(driver.link_timeout_ms));
  if (!(driver.degraded_window_ms >= 10 * driver.period_ms))
    fail("driver.degraded_window_ms", "expected at least 10 periods (driver.period_ms = " + num_str(driver.period_ms) +
                                          "), got " + num_str(driver.degraded_window_ms));

  if (!(c.simulation.contact_timeconst_s >= 2 * c.simulation.timestep_s))
    fail("simulation.contact_timeconst_s",
         "expected at least twice simulation.timestep_s (MuJoCo's stability rule), got " +
             num_str(c.simulation.contact_timeconst_s));
  if (!(c.camera.distance_jitter_mm < 0.5 * c.camera.distance_mm))
    fail("camera.distance_jitter_mm",
         "expected less than half of camera.distance_mm, got " + num_str(c.camera.distance_jitter_mm));
  if (!(c.execution.frame_period_s >= c.simulation.timestep_s))
    fail("execution.frame_period_s",
         "expected at least simulation.timestep_s, got " + num_str(c.execution.frame_period_s));
}

Config parse_table(const toml::table& root, const std::string& profile_override = "") {
  Config c;
  std::map<std::string, Handler> fingers;
  for (std::size_t i = 0; i < 4; ++i) fingers[kFingerNames[i]] = section_reader(c.hand.fingers[i]);
  const std::map<std::string, Handler> top = {
      {"vision", section_reader(c.vision)},         {"hand", section_reader(c.hand, fingers)},
      {"quality", section_reader(c.quality)},       {"ga", section_reader(c.ga)},
      {"exhaustive", section_reader(c.exhaustive)}, {"trajectory", section_reader(c.trajectory)},
      {"simulation", section_reader(c.simulation)}, {"camera", section_reader(c.camera)},
      {"execution", section_reader(c.execution)},   {"scene", section_reader(c.scene)},
      {"driver", section_reader(c.driver)},         {"realism", section_reader(c.realism)},
  };
  // The realism profile comes first: the file's own keys (in any section) override it.
  std::string profile = c.realism.profile;
  if (const toml::node* r = root.get("realism"))
    if (const toml::table* rt = r->as_table())
      if (const toml::node* p = rt->get("profile")) profile = as_string(*p, "realism.profile");
  if (!profile_override.empty()) profile = profile_override;
  apply_profile(c, profile);
  read_table(root, "", top);
  if (!profile_override.empty()) c.realism.profile = profile_override;
  c.validate();
  return c;
}

}  // namespace

const std::array<const char*, 12> kSectionNames = {"vision",     "hand",       "quality",    "ga",
                                                   "exhaustive", "trajectory", "simulation", "camera",
                                                   "execution",  "scene",      "driver",     "realism"};

std::string choices_display(const std::string& choices) {
  std::string list = choices;
  std::replace(list.begin(), list.end(), '|', '/');
  return list;
}

#define VGRASP_SECTION_NAME(S, NAME) \
  template <>                        \
  const char* section_name<S>() {    \
    return NAME;                     \
  }
VGRASP_SECTION_NAME(VisionConfig, "vision")
VGRASP_SECTION_NAME(HandConfig, "hand")
VGRASP_SECTION_NAME(FingerConfig, "hand.finger")
VGRASP_SECTION_NAME(QualityConfig, "quality")
VGRASP_SECTION_NAME(GAConfig, "ga")
VGRASP_SECTION_NAME(ExhaustiveConfig, "exhaustive")
VGRASP_SECTION_NAME(TrajectoryConfig, "trajectory")
VGRASP_SECTION_NAME(SimulationConfig, "simulation")
VGRASP_SECTION_NAME(CameraConfig, "camera")
VGRASP_SECTION_NAME(ExecutionConfig, "execution")
VGRASP_SECTION_NAME(SceneConfig, "scene")
VGRASP_SECTION_NAME(DriverConfig, "driver")
VGRASP_SECTION_NAME(RealismConfig, "realism")
#undef VGRASP_SECTION_NAME

template <class Section>
std::vector<FieldInfo> section_fields() {
  Section s;
  std::vector<FieldInfo> out;
  for (const Field& f : fields_of(s)) out.push_back(info_of(f));
  return out;
}

std::vector<FieldInfo> section_fields(const std::string& section) {
  Config c;
  std::vector<FieldInfo> out;
  bool found = false;
  for_each_section(c, [&](const std::string& name, const std::vector<Field>& fields) {
    if (found || !(name == section || (section == "hand.finger" && name == "hand.thumb"))) return;
    found = true;
    for (const Field& f : fields) out.push_back(info_of(f));
  });
  if (!found) throw ConfigError(section + ": unknown section");
  return out;
}

template <class Section>
FieldValue get_field(const Section& s, const std::string& name, const char* section) {
  const std::string sec = section ? section : section_name<Section>();
  return value_of(find_field(const_fields(s), sec, name));
}

template <class Section>
void set_field(Section& s, const std::string& name, const FieldValue& v, const char* section) {
  const std::string sec = section ? section : section_name<Section>();
  Section trial = s;  // written and checked on a copy: a rejected value changes nothing
  const std::vector<Field> fields = fields_of(trial);
  const Field& f = find_field(fields, sec, name);
  write_field(f, v, sec + "." + name);
  check_field(sec, f);
  s = trial;
}

#define VGRASP_FIELD_ACCESS(S)                                                 \
  template std::vector<FieldInfo> section_fields<S>();                         \
  template FieldValue get_field<S>(const S&, const std::string&, const char*); \
  template void set_field<S>(S&, const std::string&, const FieldValue&, const char*);
VGRASP_FIELD_ACCESS(VisionConfig)
VGRASP_FIELD_ACCESS(HandConfig)
VGRASP_FIELD_ACCESS(FingerConfig)
VGRASP_FIELD_ACCESS(QualityConfig)
VGRASP_FIELD_ACCESS(GAConfig)
VGRASP_FIELD_ACCESS(ExhaustiveConfig)
VGRASP_FIELD_ACCESS(TrajectoryConfig)
VGRASP_FIELD_ACCESS(SimulationConfig)
VGRASP_FIELD_ACCESS(CameraConfig)
VGRASP_FIELD_ACCESS(ExecutionConfig)
VGRASP_FIELD_ACCESS(SceneConfig)
VGRASP_FIELD_ACCESS(DriverConfig)
VGRASP_FIELD_ACCESS(RealismConfig)
#undef VGRASP_FIELD_ACCESS

void apply_quality_preset(QualityConfig& q, const std::string& name, const std::string& key) {
  if (name == "default") {
    q = QualityConfig{};
  } else if (name == "paper") {
    q = QualityConfig{};
    q.require_force_closure = false;
  } else {
    fail(key, "expected \"default\" or \"paper\", got \"" + name + "\"");
  }
  q.preset = name;
}

void apply_ga_preset(GAConfig& g, const std::string& name, const std::string& key) {
  if (name == "default") {
    g = GAConfig{};
  } else if (name == "paper") {
    g = GAConfig{};
    g.islands = 1;
    g.polish_elites = 1;
  } else {
    fail(key, "expected \"default\" or \"paper\", got \"" + name + "\"");
  }
  g.preset = name;
}

void Config::validate() const {
  // Every key against its own description (type, bounds, choices), then the rules that
  // join several keys.
  for_each_section(*this,
                   [](const std::string& section, const std::vector<Field>& fields) { check_fields(section, fields); });
  validate_rules(*this);
}

Config Config::from_toml_string(const std::string& text, const std::string& source) {
  return from_toml_string(text, source, "");
}

Config Config::from_toml_file(const std::string& path) { return from_toml_file(path, ""); }

Config Config::from_toml_string(const std::string& text, const std::string& source, const std::string& profile) {
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << source << ":" << e.source().begin.line << ":" << e.source().begin.column << ": " << e.description();
    throw ConfigError(os.str());
  }
  return parse_table(root, profile);
}

Config Config::from_toml_file(const std::string& path, const std::string& profile) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ": cannot open configuration file");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw ConfigError(path + ": cannot read configuration file");
  return from_toml_string(ss.str(), path, profile);
}

toml::table config_table(const Config& c) {
  toml::table root;
  for_each_section(c, [&root](const std::string& section, const std::vector<Field>& fields) {
    const auto dot = section.find('.');
    if (dot == std::string::npos) {
      root.insert(section, fields_to_toml(fields));
    } else {  // a finger's table inside [hand], written only when it sets something
      toml::table t = fields_to_toml(fields);
      if (!t.empty()) root[section.substr(0, dot)].as_table()->insert(section.substr(dot + 1), std::move(t));
    }
  });
  return root;
}

std::string Config::to_toml() const {
  std::ostringstream os;
  os << config_table(*this);
  return os.str();
}

}  // namespace vgrasp
