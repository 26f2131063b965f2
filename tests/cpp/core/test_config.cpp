// Configuration: defaults, TOML round trip, and errors that name the key.
#include <gtest/gtest.h>

#include <limits>
#include <set>
#include <string>
#include <vector>

#include "../test_support.h"
#include "core/config.h"
#include "core/errors.h"

using namespace vgrasp;
using vgrasp::test::TempDir;

namespace {

/// Expects a ConfigError whose message starts with "<key>:" (errors name the key).
void expect_key_error(const std::string& toml, const std::string& key) {
  try {
    Config::from_toml_string(toml);
    ADD_FAILURE() << "no ConfigError for:\n" << toml;
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(key + ":", 0), 0u) << "message \"" << msg << "\" does not start with \"" << key << ":\"";
  }
}

void expect_points_eq(const Polygon& a, const Polygon& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].x(), b[i].x()) << i;
    EXPECT_EQ(a[i].y(), b[i].y()) << i;
  }
}

template <class T>
void expect_opt_eq(const std::optional<T>& a, const std::optional<T>& b, const char* what) {
  ASSERT_EQ(a.has_value(), b.has_value()) << what;
  if (a) {
    EXPECT_EQ(*a, *b) << what;
  }
}

void expect_configs_equal(const Config& a, const Config& b) {
  EXPECT_EQ(a.vision.flood_tolerance, b.vision.flood_tolerance);
  EXPECT_EQ(a.vision.flood_range, b.vision.flood_range);
  EXPECT_EQ(a.vision.connectivity, b.vision.connectivity);
  EXPECT_EQ(a.vision.median_size, b.vision.median_size);
  EXPECT_EQ(a.vision.min_area_px, b.vision.min_area_px);
  EXPECT_EQ(a.vision.smoothing_sigma_px, b.vision.smoothing_sigma_px);
  EXPECT_EQ(a.vision.band_px, b.vision.band_px);
  EXPECT_EQ(a.vision.sample_spacing_px, b.vision.sample_spacing_px);
  EXPECT_EQ(a.vision.normal_width_px, b.vision.normal_width_px);

  EXPECT_EQ(a.hand.force_limit, b.hand.force_limit);
  EXPECT_EQ(a.hand.range_scale, b.hand.range_scale);
  expect_opt_eq(a.hand.tip_radius_px, b.hand.tip_radius_px, "hand.tip_radius_px");
  for (std::size_t i = 0; i < 4; ++i) {
    SCOPED_TRACE(kFingerNames[i]);
    const FingerConfig& fa = a.hand.fingers[i];
    const FingerConfig& fb = b.hand.fingers[i];
    ASSERT_EQ(fa.start_px.has_value(), fb.start_px.has_value());
    if (fa.start_px) {
      EXPECT_EQ(*fa.start_px, *fb.start_px);
    }
    ASSERT_EQ(fa.range_centre_px.has_value(), fb.range_centre_px.has_value());
    if (fa.range_centre_px) {
      EXPECT_EQ(*fa.range_centre_px, *fb.range_centre_px);
    }
    ASSERT_EQ(fa.range_polygon_px.has_value(), fb.range_polygon_px.has_value());
    if (fa.range_polygon_px) expect_points_eq(*fa.range_polygon_px, *fb.range_polygon_px);
    expect_opt_eq(fa.tip_radius_px, fb.tip_radius_px, "tip_radius_px");
  }

  EXPECT_EQ(a.quality.eps, b.quality.eps);
  EXPECT_EQ(a.quality.force_model, b.quality.force_model);

  EXPECT_EQ(a.ga.population, b.ga.population);
  EXPECT_EQ(a.ga.generations, b.ga.generations);
  EXPECT_EQ(a.ga.random_seed, b.ga.random_seed);
  EXPECT_EQ(a.ga.rate_replication, b.ga.rate_replication);
  EXPECT_EQ(a.ga.rate_crossover, b.ga.rate_crossover);
  EXPECT_EQ(a.ga.rate_mutation, b.ga.rate_mutation);
  EXPECT_EQ(a.ga.rate_interpolation, b.ga.rate_interpolation);
  EXPECT_EQ(a.ga.rate_extrapolation, b.ga.rate_extrapolation);
  EXPECT_EQ(a.ga.mutation_sigma, b.ga.mutation_sigma);
  EXPECT_EQ(a.ga.extrapolation_beta, b.ga.extrapolation_beta);
  EXPECT_EQ(a.ga.elitism, b.ga.elitism);
  EXPECT_EQ(a.ga.init, b.ga.init);

  EXPECT_EQ(a.exhaustive.samples, b.exhaustive.samples);

  EXPECT_EQ(a.trajectory.approach_distance_px, b.trajectory.approach_distance_px);
  EXPECT_EQ(a.trajectory.clearance_px, b.trajectory.clearance_px);
  EXPECT_EQ(a.trajectory.points, b.trajectory.points);
}

}  // namespace

TEST(Config, DefaultsValidate) {
  const Config c;
  EXPECT_NO_THROW(c.validate());
  // A few documented defaults (population 200, generations 100; the paper's force model).
  EXPECT_EQ(c.ga.population, 200);
  EXPECT_EQ(c.ga.generations, 100);
  EXPECT_TRUE(c.ga.elitism);
  EXPECT_EQ(c.quality.force_model, "paper");
  EXPECT_EQ(c.quality.eps, 1e-9);
  EXPECT_EQ(c.vision.median_size % 2, 1);
}

TEST(Config, EmptyTextGivesDefaults) { expect_configs_equal(Config::from_toml_string(""), Config{}); }

TEST(Config, DefaultsRoundTrip) {
  const Config c;
  expect_configs_equal(Config::from_toml_string(c.to_toml()), c);
}

TEST(Config, NonDefaultValuesRoundTrip) {
  Config c;
  c.vision.flood_tolerance = 17;
  c.vision.flood_range = "floating";
  c.vision.connectivity = 8;
  c.vision.median_size = 7;
  c.vision.min_area_px = 1234;
  c.vision.smoothing_sigma_px = 1.0 / 3.0;  // not a short decimal: needs full precision
  c.vision.band_px = 2.5;
  c.vision.sample_spacing_px = 0.7;
  c.vision.normal_width_px = 8.25;
  c.hand.force_limit = 1.7;
  c.hand.range_scale = 0.9;
  c.hand.tip_radius_px = 11.125;
  c.hand.fingers[1].start_px = Vec2(600.5, 30.25);
  c.hand.fingers[1].range_centre_px = Vec2(400, 150);
  c.hand.fingers[1].range_polygon_px = Polygon{{300, 50}, {300, 250}, {500, 250}, {500, 50}};
  c.hand.fingers[3].tip_radius_px = 9.0;
  c.quality.eps = 1e-7;
  c.quality.force_model = "relaxed";
  c.ga.population = 64;
  c.ga.generations = 33;
  c.ga.random_seed = 123456789012ULL;
  c.ga.rate_replication = 0.2;
  c.ga.rate_crossover = 0.1;
  c.ga.rate_mutation = 0.4;
  c.ga.rate_interpolation = 0.05;
  c.ga.rate_extrapolation = 0.25;
  c.ga.mutation_sigma = 0.0123456789;
  c.ga.extrapolation_beta = 0.75;
  c.ga.elitism = false;
  c.ga.init = "uniform";
  c.exhaustive.samples = 96;
  c.trajectory.approach_distance_px = 31.5;
  c.trajectory.clearance_px = 0.0;
  c.trajectory.points = 120;
  ASSERT_NO_THROW(c.validate());
  const std::string text = c.to_toml();
  Config back;
  ASSERT_NO_THROW(back = Config::from_toml_string(text)) << text;
  expect_configs_equal(back, c);
  // And a second trip is a fixed point.
  EXPECT_EQ(back.to_toml(), text);
}

TEST(Config, FileRoundTrip) {
  TempDir dir;
  Config c;
  c.ga.population = 50;
  c.hand.fingers[0].start_px = Vec2(1, 2);
  vgrasp::test::write_text(dir.file("c.toml"), c.to_toml());
  expect_configs_equal(Config::from_toml_file(dir.file("c.toml")), c);
}

TEST(Config, UnknownKeyNamesTheKey) {
  expect_key_error("[ga]\npopulaton = 10\n", "ga.populaton");
  expect_key_error("[visoin]\nflood_tolerance = 10\n", "visoin");
  expect_key_error("[hand.index]\nstart = [1.0, 2.0]\n", "hand.index.start");
  expect_key_error("[hand.pinky]\ntip_radius_px = 3.0\n", "hand.pinky");
  expect_key_error("[trajectory]\npoints = 80\nclearence_px = 1.0\n", "trajectory.clearence_px");
}

TEST(Config, WrongTypeNamesTheKey) {
  expect_key_error("[ga]\npopulation = \"x\"\n", "ga.population");
  expect_key_error("[ga]\npopulation = 10.5\n", "ga.population");
  expect_key_error("[ga]\nelitism = 1\n", "ga.elitism");
  expect_key_error("[quality]\nforce_model = 3\n", "quality.force_model");
  expect_key_error("[vision]\nband_px = \"wide\"\n", "vision.band_px");
  expect_key_error("ga = 3\n", "ga");
  expect_key_error("[hand.index]\nstart_px = [1.0, 2.0, 3.0]\n", "hand.index.start_px");
  expect_key_error("[hand.index]\nrange_polygon_px = [[0.0, 0.0], [1.0, \"a\"], [2.0, 0.0]]\n",
                   "hand.index.range_polygon_px[1][1]");
}

TEST(Config, IntegerAcceptedForFloat) {
  const Config c = Config::from_toml_string("[ga]\nmutation_sigma = 1\n[hand]\nforce_limit = 2\n");
  EXPECT_EQ(c.ga.mutation_sigma, 1.0);
  EXPECT_EQ(c.hand.force_limit, 2.0);
}

TEST(Config, ImpossibleValuesNameTheKey) {
  expect_key_error("[ga]\npopulation = -5\n", "ga.population");
  expect_key_error("[ga]\npopulation = 1\n", "ga.population");
  expect_key_error("[ga]\nrandom_seed = -1\n", "ga.random_seed");
  expect_key_error("[ga]\nrate_mutation = -0.1\n", "ga.rate_mutation");
  expect_key_error("[ga]\nmutation_sigma = 0.0\n", "ga.mutation_sigma");
  expect_key_error("[ga]\ninit = \"everywhere\"\n", "ga.init");
  expect_key_error("[hand]\ntip_radius_px = 0.0\n", "hand.tip_radius_px");
  expect_key_error("[hand]\ntip_radius_px = -2.0\n", "hand.tip_radius_px");
  expect_key_error("[hand.ring]\ntip_radius_px = 0\n", "hand.ring.tip_radius_px");
  expect_key_error("[hand]\nforce_limit = 0.0\n", "hand.force_limit");
  expect_key_error("[vision]\nmedian_size = 4\n", "vision.median_size");
  expect_key_error("[vision]\nmedian_size = 0\n", "vision.median_size");
  expect_key_error("[vision]\nconnectivity = 6\n", "vision.connectivity");
  expect_key_error("[vision]\nflood_range = \"sometimes\"\n", "vision.flood_range");
  expect_key_error("[quality]\nforce_model = \"magic\"\n", "quality.force_model");
  expect_key_error("[quality]\neps = 0.0\n", "quality.eps");
  expect_key_error("[exhaustive]\nsamples = 2\n", "exhaustive.samples");
  expect_key_error("[trajectory]\npoints = 3\n", "trajectory.points");
  expect_key_error("[hand.middle]\nrange_polygon_px = [[0.0, 0.0], [1.0, 1.0]]\n", "hand.middle.range_polygon_px");
  expect_key_error("[hand.middle]\nrange_polygon_px = [[0.0, 0.0], [1.0, 1.0], [2.0, 2.0]]\n",
                   "hand.middle.range_polygon_px");
}

TEST(Config, ValidateNamesTheKeyOfAStructValue) {
  Config c;
  c.ga.population = -3;
  VG_EXPECT_THROW_MSG(c.validate(), ConfigError, "ga.population");
  Config d;
  d.quality.force_model = "unknown";
  VG_EXPECT_THROW_MSG(d.validate(), ConfigError, "quality.force_model");
}

TEST(Config, WorkingSize) {
  EXPECT_EQ(Config{}.vision.working_size_px, 640);
  for (int v : {0, 160, 640, 3840, 100000}) {
    const Config c = Config::from_toml_string("[vision]\nworking_size_px = " + std::to_string(v) + "\n");
    EXPECT_EQ(c.vision.working_size_px, v);
    EXPECT_EQ(Config::from_toml_string(c.to_toml()).vision.working_size_px, v);
  }
  for (const char* bad : {"-1", "1", "159", "100001"}) {
    SCOPED_TRACE(bad);
    VG_EXPECT_THROW_MSG(Config::from_toml_string(std::string("[vision]\nworking_size_px = ") + bad + "\n"), ConfigError,
                        "vision.working_size_px: expected 0 (off) or 160..100000 px, got " + std::string(bad));
  }
  expect_key_error("[vision]\nworking_size_px = 640.5\n", "vision.working_size_px");
  expect_key_error("[vision]\nworking_size_px = \"auto\"\n", "vision.working_size_px");
  Config c;
  c.vision.working_size_px = 20;
  VG_EXPECT_THROW_MSG(c.validate(), ConfigError, "vision.working_size_px: expected");
}

TEST(Config, ValidateRejectsNonFiniteValues) {
  // The TOML reader refuses inf and nan for every number; validate() must refuse what the
  // structs (set from C++ or Python) can hold but the TOML cannot: an infinite eps makes
  // g3 = inf / inf = NaN, an infinite beta sends extrapolated genes to inf.
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct Case {
    const char* key;
    void (*set)(Config&, double);
  };
  const Case cases[] = {
      {"quality.eps", [](Config& c, double v) { c.quality.eps = v; }},
      {"ga.extrapolation_beta", [](Config& c, double v) { c.ga.extrapolation_beta = v; }},
      {"hand.range_scale", [](Config& c, double v) { c.hand.range_scale = v; }},
      {"hand.tip_radius_px", [](Config& c, double v) { c.hand.tip_radius_px = v; }},
      {"hand.index.tip_radius_px", [](Config& c, double v) { c.hand.fingers[1].tip_radius_px = v; }},
      {"trajectory.approach_distance_px", [](Config& c, double v) { c.trajectory.approach_distance_px = v; }},
      {"trajectory.clearance_px", [](Config& c, double v) { c.trajectory.clearance_px = v; }},
      {"vision.band_px", [](Config& c, double v) { c.vision.band_px = v; }},
  };
  for (const Case& k : cases) {
    for (double v : {inf, nan}) {
      Config c;
      k.set(c, v);
      VG_EXPECT_THROW_MSG(c.validate(), ConfigError, k.key);
    }
  }
  expect_key_error("[quality]\neps = inf\n", "quality.eps");
  expect_key_error("[ga]\nextrapolation_beta = nan\n", "ga.extrapolation_beta");
}

TEST(Config, RandomSeedBeyondTomlIntegersIsRejectedOrRoundTrips) {
  // TOML integers are 64-bit signed; a seed that validates must survive to_toml.
  Config ok;
  ok.ga.random_seed = 9223372036854775807ULL;  // 2^63 - 1
  ASSERT_NO_THROW(ok.validate());
  EXPECT_EQ(Config::from_toml_string(ok.to_toml()).ga.random_seed, ok.ga.random_seed);
  Config big;
  big.ga.random_seed = 9223372036854775808ULL;  // 2^63
  bool valid = true;
  try {
    big.validate();
  } catch (const ConfigError& e) {
    valid = false;
    EXPECT_NE(std::string(e.what()).find("ga.random_seed"), std::string::npos) << e.what();
  }
  if (valid) {
    Config back;
    ASSERT_NO_THROW(back = Config::from_toml_string(big.to_toml())) << "validated seed 2^63 does not round-trip";
    EXPECT_EQ(back.ga.random_seed, big.ga.random_seed);
  }
}

TEST(Config, SyntaxErrorGivesSourceAndLine) {
  try {
    Config::from_toml_string("[ga]\npopulation = 10\ngenerations = = 3\n", "my.toml");
    ADD_FAILURE() << "no ConfigError";
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("my.toml"), std::string::npos) << msg;
    EXPECT_NE(msg.find(":3:"), std::string::npos) << "line 3 not named: " << msg;
  }
}

TEST(Config, SyntaxErrorInFileNamesTheFile) {
  TempDir dir;
  const std::string path = dir.file("bad.toml");
  vgrasp::test::write_text(path, "# comment\n[vision\nflood_tolerance = 3\n");
  try {
    Config::from_toml_file(path);
    ADD_FAILURE() << "no ConfigError";
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    EXPECT_NE(msg.find(":2:"), std::string::npos) << msg;
  }
}

TEST(Config, MissingFileIsConfigError) {
  TempDir dir;
  const std::string path = dir.file("does_not_exist.toml");
  VG_EXPECT_THROW_MSG(Config::from_toml_file(path), ConfigError, path);
}

TEST(Config, PerFingerOverridesParsed) {
  const Config c = Config::from_toml_string(
      "[hand]\n"
      "tip_radius_px = 10.5\n"
      "[hand.index]\n"
      "start_px = [600.0, 40.0]\n"
      "range_centre_px = [420, 160]\n"
      "range_polygon_px = [[350.0, 100.0], [350.0, 220.0], [490.0, 220.0], [490.0, 100.0]]\n"
      "tip_radius_px = 8\n");
  ASSERT_TRUE(c.hand.tip_radius_px.has_value());
  EXPECT_EQ(*c.hand.tip_radius_px, 10.5);
  const FingerConfig& f = c.hand.fingers[1];
  ASSERT_TRUE(f.start_px && f.range_centre_px && f.range_polygon_px && f.tip_radius_px);
  EXPECT_EQ(*f.start_px, Vec2(600, 40));
  EXPECT_EQ(*f.range_centre_px, Vec2(420, 160));
  expect_points_eq(*f.range_polygon_px, Polygon{{350, 100}, {350, 220}, {490, 220}, {490, 100}});
  EXPECT_EQ(*f.tip_radius_px, 8.0);
  for (std::size_t i : {0u, 2u, 3u}) {
    EXPECT_FALSE(c.hand.fingers[i].start_px.has_value()) << kFingerNames[i];
    EXPECT_FALSE(c.hand.fingers[i].range_polygon_px.has_value()) << kFingerNames[i];
  }
}

TEST(Config, FingerNames) {
  EXPECT_STREQ(kFingerNames[0], "thumb");
  EXPECT_STREQ(kFingerNames[1], "index");
  EXPECT_STREQ(kFingerNames[2], "middle");
  EXPECT_STREQ(kFingerNames[3], "ring");
}

namespace vgrasp {
namespace {

TEST(ConfigExecutionSections, ParseValidateAndRoundTrip) {
  const Config c = Config::from_toml_string(
      "[simulation]\ntimestep_s = 0.002\nobject_mass_g = 55\n[camera]\nmirror = true\ntilt_max_deg = 2\n"
      "[execution]\nseed = \"given\"\nbroyden = true\nplan_attempts = 2\nlift_mm = 30\n");
  EXPECT_EQ(c.simulation.timestep_s, 0.002);
  ASSERT_TRUE(c.simulation.object_mass_g.has_value());
  EXPECT_EQ(*c.simulation.object_mass_g, 55.0);
  EXPECT_FALSE(c.simulation.object_height_mm.has_value());
  EXPECT_TRUE(c.camera.mirror);
  EXPECT_EQ(c.execution.seed, "given");
  EXPECT_TRUE(c.execution.broyden);
  EXPECT_EQ(c.execution.plan_attempts, 2);
  const Config back = Config::from_toml_string(c.to_toml());
  EXPECT_EQ(back.to_toml(), c.to_toml());
  EXPECT_EQ(*back.simulation.object_mass_g, 55.0);
  EXPECT_EQ(back.execution.lift_mm, 30.0);
}

TEST(ConfigExecutionSections, BadValuesNameTheKey) {
  auto expect = [](const std::string& text, const std::string& key) {
    try {
      Config::from_toml_string(text);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const ConfigError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(key + ":", 0), 0u) << e.what();
    }
  };
  expect("[simulation]\nfoo = 1\n", "simulation.foo");
  expect("[simulation]\ntimestep_s = 0.5\n", "simulation.timestep_s");
  expect("[simulation]\ncontact_timeconst_s = 0.001\n", "simulation.contact_timeconst_s");
  expect("[simulation]\nobject_friction = -1\n", "simulation.object_friction");
  expect("[camera]\ntilt_max_deg = 45\n", "camera.tilt_max_deg");
  expect("[camera]\nmirror = 1\n", "camera.mirror");
  expect("[camera]\ndistance_jitter_mm = 400\n", "camera.distance_jitter_mm");
  expect("[execution]\nseed = \"clicked\"\n", "execution.seed");
  expect("[execution]\nforce_tolerance = 1.5\n", "execution.force_tolerance");
  expect("[execution]\nservo_max_iterations = 0\n", "execution.servo_max_iterations");
  expect("[execution]\nframe_period_s = \"fast\"\n", "execution.frame_period_s");
  expect("execution = 3\n", "execution");
}

// The field tables' generic access (what the Python attributes use): every key of a
// section reads back what the file gives it; a bad assignment names the key and leaves the
// section as it was.
TEST(ConfigFieldAccess, ReadsWritesAndRejectsAsTheFileDoes) {
  const Config c = Config::from_toml_string(
      "[execution]\nrange_inset_mm = 2.5\nplan_attempts = 3\nseed = \"given\"\n"
      "[simulation]\nobject_mass_g = 12\n[realism]\nlink_collisions = true\n");
  EXPECT_EQ(std::get<double>(get_field(c.execution, "range_inset_mm")), 2.5);
  EXPECT_EQ(std::get<int>(get_field(c.execution, "plan_attempts")), 3);
  EXPECT_EQ(std::get<std::string>(get_field(c.execution, "seed")), "given");
  EXPECT_EQ(std::get<double>(get_field(c.simulation, "object_mass_g")), 12.0);
  EXPECT_TRUE(std::holds_alternative<std::monostate>(get_field(SimulationConfig{}, "object_mass_g")));
  EXPECT_TRUE(std::get<bool>(get_field(c.realism, "link_collisions")));
  EXPECT_STREQ(section_name<DriverConfig>(), "driver");

  // Every key of a section is listed and readable, and a value written through the
  // generic access comes back out of the file form unchanged.
  Config w;
  for (const FieldInfo& f : section_fields<ExecutionConfig>()) {
    const FieldValue v = get_field(c.execution, f.name);
    set_field(w.execution, f.name, v);
    EXPECT_EQ(get_field(w.execution, f.name), v) << f.name;
  }
  EXPECT_EQ(w.to_toml(), [&] {
    Config x;
    x.execution = c.execution;
    return x.to_toml();
  }());

  ExecutionConfig e;
  set_field(e, "range_inset_mm", FieldValue(3));  // an integer is a number
  EXPECT_EQ(e.range_inset_mm, 3.0);
  SimulationConfig s;
  set_field(s, "object_mass_g", FieldValue(20.0));
  EXPECT_EQ(s.object_mass_g, std::optional<double>(20.0));
  set_field(s, "object_mass_g", FieldValue(std::monostate{}));
  EXPECT_FALSE(s.object_mass_g.has_value());

  auto expect_error = [](ExecutionConfig& sec, const std::string& key, const FieldValue& v, const std::string& msg) {
    const FieldValue before = get_field(sec, key);
    try {
      set_field(sec, key, v);
      ADD_FAILURE() << "no ConfigError for " << key;
    } catch (const ConfigError& err) {
      EXPECT_EQ(std::string(err.what()), msg);
    }
    EXPECT_EQ(get_field(sec, key), before) << key;
  };
  expect_error(e, "range_inset_mm", FieldValue(-1.0),
               "execution.range_inset_mm: expected a number from 0 to 20, got -1");
  expect_error(e, "range_inset_mm", FieldValue(std::string("4")),
               "execution.range_inset_mm: expected a number, got text");
  expect_error(e, "plan_attempts", FieldValue(2.0), "execution.plan_attempts: expected an integer, got a number");
  expect_error(e, "seed", FieldValue(std::string("clicked")),
               "execution.seed: expected one of auto/given, got \"clicked\"");
  try {
    set_field(e, "no_such_key", FieldValue(1));
    ADD_FAILURE() << "no ConfigError for an unknown key";
  } catch (const ConfigError& err) {
    EXPECT_STREQ(err.what(), "execution.no_such_key: unknown key");
  }
}

}  // namespace

// Every section, the older six and [hand]'s fingers included, comes from one table: its keys
// are listed once with a doc, read and written through the same access, and checked as the
// file's values are.
TEST(ConfigFieldAccess, EverySectionIsDescribedOnce) {
  for (const char* name : kSectionNames) {
    const std::vector<FieldInfo> fields = section_fields(name);
    ASSERT_FALSE(fields.empty()) << name;
    std::set<std::string> names;
    for (const FieldInfo& f : fields) {
      EXPECT_FALSE(f.doc.empty()) << name << "." << f.name;
      EXPECT_TRUE(names.insert(f.name).second) << name << "." << f.name << " twice";
    }
  }
  EXPECT_EQ(section_fields("hand.finger").size(), 4u);
  VG_EXPECT_THROW_MSG(section_fields("nosuch"), ConfigError, "nosuch: unknown section");

  const Config c = Config::from_toml_string(
      "[hand.index]\nstart_px = [1.0, 2.0]\nrange_polygon_px = [[0, 0], [10, 0], [0, 10]]\n"
      "[ga]\nrandom_seed = 1099511627776\n");
  EXPECT_EQ(std::get<Polygon>(get_field(c.hand.fingers[1], "start_px", "hand.index")), Polygon{Vec2(1, 2)});
  EXPECT_EQ(std::get<Polygon>(get_field(c.hand.fingers[1], "range_polygon_px", "hand.index")).size(), 3u);
  EXPECT_TRUE(std::holds_alternative<std::monostate>(get_field(c.hand.fingers[0], "start_px", "hand.thumb")));
  EXPECT_EQ(std::get<long long>(get_field(c.ga, "random_seed")), 1099511627776LL);
  EXPECT_EQ(Config::from_toml_string(c.to_toml()).hand.fingers[1].range_polygon_px, c.hand.fingers[1].range_polygon_px);

  auto expect_error = [](auto& sec, const std::string& key, const FieldValue& v, const char* section,
                         const std::string& msg) {
    const auto before = sec;
    try {
      set_field(sec, key, v, section);
      ADD_FAILURE() << "no ConfigError for " << key;
    } catch (const ConfigError& err) {
      EXPECT_EQ(std::string(err.what()), msg);
    }
    EXPECT_EQ(get_field(sec, key, section), get_field(before, key, section)) << key;
  };
  FingerConfig f = c.hand.fingers[1];
  expect_error(f, "range_polygon_px", FieldValue(Polygon{Vec2(0, 0), Vec2(1, 1)}), "hand.index",
               "hand.index.range_polygon_px: expected at least 3 points, got 2");
  expect_error(f, "start_px", FieldValue(2.0), "hand.index",
               "hand.index.start_px: expected a point [x, y] or None, got a number");
  VisionConfig v;
  expect_error(v, "median_size", FieldValue(4), nullptr,
               "vision.median_size: expected an odd integer from 1 to 31, got 4");
  expect_error(v, "connectivity", FieldValue(6), nullptr, "vision.connectivity: expected one of 4/8, got 6");
  expect_error(v, "working_size_px", FieldValue(100), nullptr,
               "vision.working_size_px: expected 0 (off) or 160..100000 px, got 100");
  GAConfig g;
  expect_error(g, "mutation_sigma", FieldValue(0.0), nullptr,
               "ga.mutation_sigma: expected a number more than 0 and at most 1, got 0");
  expect_error(g, "random_seed", FieldValue(-1), nullptr, "ga.random_seed: expected a non-negative integer, got -1");
  expect_error(g, "preset", FieldValue(std::string("paper")), nullptr,
               "ga.preset: a preset's name: apply the preset instead (apply_preset)");
  set_field(g, "random_seed", FieldValue(1LL << 40));
  EXPECT_EQ(g.random_seed, 1ULL << 40);
  // A subnormal value out of bounds still gets the key's message (its text reads back).
  VG_EXPECT_THROW_MSG(Config::from_toml_string("[realism]\ntip_compliance_mm_per_n = -1e-320\n"), ConfigError,
                      "realism.tip_compliance_mm_per_n: expected a number from 0 to 20, got -1e-320");
}

}  // namespace vgrasp
