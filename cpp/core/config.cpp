#define TOML_HEADER_ONLY 1
#define TOML_EXCEPTIONS 1
#include "core/config.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <toml++/toml.h>

#include "core/errors.h"

namespace vgrasp {

const std::array<const char*, 4> kFingerNames = {"thumb", "index", "middle", "ring"};

namespace {

[[noreturn]] void fail(const std::string& key, const std::string& what) {
  throw ConfigError(key + ": " + what);
}

std::string type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a float";
    case toml::node_type::boolean: return "a boolean";
    default: return "a date or time";
  }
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
  if (!a || a->size() != 2) fail(key, "expected a point [x, y], got " + (a ? "an array of " + std::to_string(a->size()) : type_name(n)));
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

Config parse_table(const toml::table& root) {
  Config c;
  auto num = [](double& dst) { return [&dst](const toml::node& n, const std::string& k) { dst = as_number(n, k); }; };
  auto integer = [](int& dst) {
    return [&dst](const toml::node& n, const std::string& k) {
      const long long v = as_int(n, k);
      if (v < -2147483647LL || v > 2147483647LL) fail(k, "value out of range");
      dst = static_cast<int>(v);
    };
  };
  auto str = [](std::string& dst) { return [&dst](const toml::node& n, const std::string& k) { dst = as_string(n, k); }; };
  auto boolean = [](bool& dst) { return [&dst](const toml::node& n, const std::string& k) { dst = as_bool(n, k); }; };

  std::map<std::string, Handler> top;
  top["vision"] = [&](const toml::node& n, const std::string& k) {
    VisionConfig& v = c.vision;
    read_table(as_table(n, k), k,
               {{"flood_tolerance", integer(v.flood_tolerance)}, {"flood_range", str(v.flood_range)},
                {"connectivity", integer(v.connectivity)}, {"median_size", integer(v.median_size)},
                {"min_area_px", integer(v.min_area_px)}, {"smoothing_sigma_px", num(v.smoothing_sigma_px)},
                {"band_px", num(v.band_px)}, {"sample_spacing_px", num(v.sample_spacing_px)},
                {"normal_width_px", num(v.normal_width_px)}});
  };
  top["hand"] = [&](const toml::node& n, const std::string& k) {
    HandConfig& h = c.hand;
    std::map<std::string, Handler> hh = {
        {"force_limit", num(h.force_limit)},
        {"range_scale", num(h.range_scale)},
        {"tip_radius_px", [&h](const toml::node& n2, const std::string& k2) { h.tip_radius_px = as_number(n2, k2); }}};
    for (std::size_t i = 0; i < 4; ++i) {
      FingerConfig& f = h.fingers[i];
      hh[kFingerNames[i]] = [&f](const toml::node& n2, const std::string& k2) {
        read_table(as_table(n2, k2), k2,
                   {{"start_px", [&f](const toml::node& n3, const std::string& k3) { f.start_px = as_point(n3, k3); }},
                    {"range_centre_px", [&f](const toml::node& n3, const std::string& k3) { f.range_centre_px = as_point(n3, k3); }},
                    {"range_polygon_px", [&f](const toml::node& n3, const std::string& k3) { f.range_polygon_px = as_polygon(n3, k3); }},
                    {"tip_radius_px", [&f](const toml::node& n3, const std::string& k3) { f.tip_radius_px = as_number(n3, k3); }}});
      };
    }
    read_table(as_table(n, k), k, hh);
  };
  top["quality"] = [&](const toml::node& n, const std::string& k) {
    read_table(as_table(n, k), k,
               {{"eps", num(c.quality.eps)}, {"force_model", str(c.quality.force_model)},
                {"fingertip_fit", boolean(c.quality.fingertip_fit)},
                {"fingertip_fit_tolerance_px", num(c.quality.fingertip_fit_tolerance_px)}});
  };
  top["ga"] = [&](const toml::node& n, const std::string& k) {
    GAConfig& g = c.ga;
    read_table(as_table(n, k), k,
               {{"population", integer(g.population)}, {"generations", integer(g.generations)},
                {"random_seed", [&g](const toml::node& n2, const std::string& k2) {
                   const long long v = as_int(n2, k2);
                   if (v < 0) fail(k2, "expected a non-negative integer, got " + std::to_string(v));
                   g.random_seed = static_cast<unsigned long long>(v);
                 }},
                {"rate_replication", num(g.rate_replication)}, {"rate_crossover", num(g.rate_crossover)},
                {"rate_mutation", num(g.rate_mutation)}, {"rate_interpolation", num(g.rate_interpolation)},
                {"rate_extrapolation", num(g.rate_extrapolation)}, {"mutation_sigma", num(g.mutation_sigma)},
                {"mutation_sigma_final", num(g.mutation_sigma_final)},
                {"extrapolation_beta", num(g.extrapolation_beta)}, {"elitism", boolean(g.elitism)}, {"polish", boolean(g.polish)},
                {"init", str(g.init)}});
  };
  top["exhaustive"] = [&](const toml::node& n, const std::string& k) {
    read_table(as_table(n, k), k, {{"samples", integer(c.exhaustive.samples)}});
  };
  top["trajectory"] = [&](const toml::node& n, const std::string& k) {
    TrajectoryConfig& t = c.trajectory;
    read_table(as_table(n, k), k,
               {{"approach_distance_px", num(t.approach_distance_px)}, {"clearance_px", num(t.clearance_px)},
                {"points", integer(t.points)}});
  };
  read_table(root, "", top);
  c.validate();
  return c;
}

void require(bool ok, const std::string& key, const std::string& what) {
  if (!ok) fail(key, what);
}

std::string num_str(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

// Coordinates and lengths in pixels are bounded: no camera image is larger, and beyond it
// the planner's arithmetic (grids, sample counts) would lose its meaning.
constexpr double kMaxPx = 1e7;

void check_point(const Vec2& p, const std::string& key) {
  require(std::isfinite(p.x()) && std::isfinite(p.y()) && std::abs(p.x()) <= kMaxPx && std::abs(p.y()) <= kMaxPx, key,
          "expected finite coordinates within +-1e7 px, got [" + num_str(p.x()) + ", " + num_str(p.y()) + "]");
}

}  // namespace

void Config::validate() const {
  // Values set from C++ or Python bypass the TOML reader: every real number must be finite.
  const std::pair<const char*, double> reals[] = {
      {"vision.smoothing_sigma_px", vision.smoothing_sigma_px},
      {"vision.band_px", vision.band_px},
      {"vision.sample_spacing_px", vision.sample_spacing_px},
      {"vision.normal_width_px", vision.normal_width_px},
      {"hand.force_limit", hand.force_limit},
      {"hand.range_scale", hand.range_scale},
      {"hand.tip_radius_px", hand.tip_radius_px.value_or(1.0)},
      {"quality.eps", quality.eps},
      {"quality.fingertip_fit_tolerance_px", quality.fingertip_fit_tolerance_px},
      {"ga.rate_replication", ga.rate_replication},
      {"ga.rate_crossover", ga.rate_crossover},
      {"ga.rate_mutation", ga.rate_mutation},
      {"ga.rate_interpolation", ga.rate_interpolation},
      {"ga.rate_extrapolation", ga.rate_extrapolation},
      {"ga.mutation_sigma", ga.mutation_sigma},
      {"ga.mutation_sigma_final", ga.mutation_sigma_final},
      {"ga.extrapolation_beta", ga.extrapolation_beta},
      {"trajectory.approach_distance_px", trajectory.approach_distance_px},
      {"trajectory.clearance_px", trajectory.clearance_px},
  };
  for (const auto& [key, value] : reals) require(std::isfinite(value), key, "expected a finite number, got " + num_str(value));
  for (std::size_t i = 0; i < 4; ++i)
    if (hand.fingers[i].tip_radius_px)
      require(std::isfinite(*hand.fingers[i].tip_radius_px), std::string("hand.") + kFingerNames[i] + ".tip_radius_px",
              "expected a finite number, got " + num_str(*hand.fingers[i].tip_radius_px));
  require(ga.random_seed <= static_cast<unsigned long long>(std::numeric_limits<std::int64_t>::max()), "ga.random_seed",
          "expected at most 2^63 - 1 (a TOML integer), got " + std::to_string(ga.random_seed));
  const VisionConfig& v = vision;
  require(v.flood_tolerance >= 0 && v.flood_tolerance <= 255, "vision.flood_tolerance",
          "expected 0..255 grey levels, got " + std::to_string(v.flood_tolerance));
  require(v.flood_range == "fixed" || v.flood_range == "floating", "vision.flood_range",
          "expected \"fixed\" or \"floating\", got \"" + v.flood_range + "\"");
  require(v.connectivity == 4 || v.connectivity == 8, "vision.connectivity",
          "expected 4 or 8, got " + std::to_string(v.connectivity));
  require(v.median_size >= 1 && v.median_size % 2 == 1 && v.median_size <= 31, "vision.median_size",
          "expected an odd size from 1 to 31 px, got " + std::to_string(v.median_size));
  require(v.min_area_px >= 1, "vision.min_area_px", "expected at least 1 px, got " + std::to_string(v.min_area_px));
  require(v.smoothing_sigma_px >= 0 && v.smoothing_sigma_px <= 10, "vision.smoothing_sigma_px",
          "expected 0..10 px, got " + num_str(v.smoothing_sigma_px));
  require(v.band_px >= 1 && v.band_px <= 10, "vision.band_px", "expected 1..10 px, got " + num_str(v.band_px));
  require(v.sample_spacing_px >= 0.1 && v.sample_spacing_px <= 1000, "vision.sample_spacing_px",
          "expected 0.1..1000 px, got " + num_str(v.sample_spacing_px));
  require(v.normal_width_px > 0 && v.normal_width_px <= 200, "vision.normal_width_px",
          "expected more than 0 and at most 200 px, got " + num_str(v.normal_width_px));

  require(hand.force_limit > 0, "hand.force_limit", "expected a positive ratio, got " + num_str(hand.force_limit));
  require(hand.range_scale > 0 && hand.range_scale <= 100, "hand.range_scale",
          "expected a factor in (0, 100], got " + num_str(hand.range_scale));
  if (hand.tip_radius_px)
    require(*hand.tip_radius_px > 0 && *hand.tip_radius_px <= kMaxPx, "hand.tip_radius_px",
            "expected a radius in (0, 1e7] px, got " + num_str(*hand.tip_radius_px));
  for (std::size_t i = 0; i < 4; ++i) {
    const FingerConfig& f = hand.fingers[i];
    const std::string k = std::string("hand.") + kFingerNames[i];
    if (f.start_px) check_point(*f.start_px, k + ".start_px");
    if (f.range_centre_px) check_point(*f.range_centre_px, k + ".range_centre_px");
    if (f.range_polygon_px) {
      require(f.range_polygon_px->size() >= 3, k + ".range_polygon_px",
              "expected at least 3 points, got " + std::to_string(f.range_polygon_px->size()));
      for (const Vec2& p : *f.range_polygon_px) check_point(p, k + ".range_polygon_px");
      require(std::abs(signed_area(*f.range_polygon_px)) > 1e-9, k + ".range_polygon_px", "the polygon encloses no area");
    }
    if (f.tip_radius_px)
      require(*f.tip_radius_px > 0 && *f.tip_radius_px <= kMaxPx, k + ".tip_radius_px",
              "expected a radius in (0, 1e7] px, got " + num_str(*f.tip_radius_px));
  }

  require(quality.eps > 0, "quality.eps", "expected a positive constant, got " + num_str(quality.eps));
  require(quality.force_model == "paper" || quality.force_model == "relaxed", "quality.force_model",
          "expected \"paper\" or \"relaxed\", got \"" + quality.force_model + "\"");
  require(quality.fingertip_fit_tolerance_px >= 0, "quality.fingertip_fit_tolerance_px",
          "expected a non-negative distance, got " + num_str(quality.fingertip_fit_tolerance_px));

  require(static_cast<double>(ga.population) * (ga.generations + 1.0) <= 1e8, "ga.population",
          "population x (generations + 1) may be at most 1e8 evaluations, got " + std::to_string(ga.population) +
              " x " + std::to_string(ga.generations + 1));
  require(ga.population >= 2 && ga.population <= 1000000, "ga.population",
          "expected 2..1000000 individuals, got " + std::to_string(ga.population));
  require(ga.generations >= 0 && ga.generations <= 1000000, "ga.generations",
          "expected 0..1000000, got " + std::to_string(ga.generations));
  const double rates[] = {ga.rate_replication, ga.rate_crossover, ga.rate_mutation, ga.rate_interpolation,
                          ga.rate_extrapolation};
  const char* rate_keys[] = {"ga.rate_replication", "ga.rate_crossover", "ga.rate_mutation", "ga.rate_interpolation",
                             "ga.rate_extrapolation"};
  double total = 0;
  for (int i = 0; i < 5; ++i) {
    require(rates[i] >= 0, rate_keys[i], "expected a non-negative rate, got " + num_str(rates[i]));
    total += rates[i];
  }
  require(total > 0, "ga.rate_*", "at least one operator rate must be positive");
  require(ga.mutation_sigma > 0 && ga.mutation_sigma <= 1, "ga.mutation_sigma",
          "expected more than 0 and at most 1, got " + num_str(ga.mutation_sigma));
  require(ga.mutation_sigma_final > 0 && ga.mutation_sigma_final <= 1, "ga.mutation_sigma_final",
          "expected more than 0 and at most 1, got " + num_str(ga.mutation_sigma_final));
  require(ga.extrapolation_beta > 0, "ga.extrapolation_beta", "expected beta > 0, got " + num_str(ga.extrapolation_beta));
  require(ga.init == "range" || ga.init == "uniform", "ga.init", "expected \"range\" or \"uniform\", got \"" + ga.init + "\"");

  require(exhaustive.samples >= 4 && exhaustive.samples <= 512, "exhaustive.samples",
          "expected 4..512 samples per finger, got " + std::to_string(exhaustive.samples));

  require(trajectory.approach_distance_px > 0 && trajectory.approach_distance_px <= kMaxPx,
          "trajectory.approach_distance_px",
          "expected a positive distance up to 1e7 px, got " + num_str(trajectory.approach_distance_px));
  require(trajectory.clearance_px >= 0 && trajectory.clearance_px <= kMaxPx, "trajectory.clearance_px",
          "expected a non-negative distance up to 1e7 px, got " + num_str(trajectory.clearance_px));
  require(trajectory.points >= 8 && trajectory.points <= 100000, "trajectory.points",
          "expected 8..100000 points, got " + std::to_string(trajectory.points));
}

Config Config::from_toml_string(const std::string& text, const std::string& source) {
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << source << ":" << e.source().begin.line << ":" << e.source().begin.column << ": " << e.description();
    throw ConfigError(os.str());
  }
  return parse_table(root);
}

Config Config::from_toml_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ": cannot open configuration file");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw ConfigError(path + ": cannot read configuration file");
  return from_toml_string(ss.str(), path);
}

std::string Config::to_toml() const {
  auto point = [](const Vec2& p) { return toml::array{p.x(), p.y()}; };
  toml::table root;
  root.insert("vision", toml::table{{"flood_tolerance", vision.flood_tolerance},
                                    {"flood_range", vision.flood_range},
                                    {"connectivity", vision.connectivity},
                                    {"median_size", vision.median_size},
                                    {"min_area_px", vision.min_area_px},
                                    {"smoothing_sigma_px", vision.smoothing_sigma_px},
                                    {"band_px", vision.band_px},
                                    {"sample_spacing_px", vision.sample_spacing_px},
                                    {"normal_width_px", vision.normal_width_px}});
  toml::table h{{"force_limit", hand.force_limit}, {"range_scale", hand.range_scale}};
  if (hand.tip_radius_px) h.insert("tip_radius_px", *hand.tip_radius_px);
  for (std::size_t i = 0; i < 4; ++i) {
    const FingerConfig& f = hand.fingers[i];
    toml::table ft;
    if (f.start_px) ft.insert("start_px", point(*f.start_px));
    if (f.range_centre_px) ft.insert("range_centre_px", point(*f.range_centre_px));
    if (f.range_polygon_px) {
      toml::array a;
      for (const Vec2& p : *f.range_polygon_px) a.push_back(point(p));
      ft.insert("range_polygon_px", a);
    }
    if (f.tip_radius_px) ft.insert("tip_radius_px", *f.tip_radius_px);
    if (!ft.empty()) h.insert(kFingerNames[i], ft);
  }
  root.insert("hand", h);
  root.insert("quality", toml::table{{"eps", quality.eps},
                                     {"force_model", quality.force_model},
                                     {"fingertip_fit", quality.fingertip_fit},
                                     {"fingertip_fit_tolerance_px", quality.fingertip_fit_tolerance_px}});
  root.insert("ga", toml::table{{"population", ga.population},
                                {"generations", ga.generations},
                                {"random_seed", static_cast<int64_t>(ga.random_seed)},
                                {"rate_replication", ga.rate_replication},
                                {"rate_crossover", ga.rate_crossover},
                                {"rate_mutation", ga.rate_mutation},
                                {"rate_interpolation", ga.rate_interpolation},
                                {"rate_extrapolation", ga.rate_extrapolation},
                                {"mutation_sigma", ga.mutation_sigma},
                                {"mutation_sigma_final", ga.mutation_sigma_final},
                                {"extrapolation_beta", ga.extrapolation_beta},
                                {"elitism", ga.elitism},
                                {"polish", ga.polish},
                                {"init", ga.init}});
  root.insert("exhaustive", toml::table{{"samples", exhaustive.samples}});
  root.insert("trajectory", toml::table{{"approach_distance_px", trajectory.approach_distance_px},
                                        {"clearance_px", trajectory.clearance_px},
                                        {"points", trajectory.points}});
  std::ostringstream os;
  os << root;
  return os.str();
}

}  // namespace vgrasp
