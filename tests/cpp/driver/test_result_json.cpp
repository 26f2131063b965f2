// The controller's result line (what vgrasp-controller prints last, what Python's
// ControllerResult.to_json() returns) stays byte for byte what it is: a result with every
// field set is written and compared with tests/data/controller_result.json. The same for
// the bare loop's line (vgrasp-controller --bare-loop, BareLoopResult.to_json()) against
// tests/data/bare_loop_result.json; its timing varies run to run, so the golden is a
// result with known values, and a real run must give the golden's keys in its order.
// Changing a format on purpose means regenerating the file (VGRASP_WRITE_GOLDEN=1) and
// saying why.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <vector>

#include "control/executor.h"
#include "driver/controller.h"

namespace vgrasp {
namespace {

ControllerResult every_field_set() {
  ControllerResult r;
  r.exit_code = kExitExecutionFailed;
  r.outcome = "execution failed";
  r.reason = "slip: the \"middle\" lost contact\tduring force control";
  r.stop = StopReason::ForceLimit;
  r.stop_cycle = 12345678901ULL;
  r.silence_at_stop_ms = 3.25;
  r.since_last_valid_ms = 0.1;
  r.share_at_stop = 0.875;
  r.signal_cycle = 42;
  r.realtime.sched_fifo = true;
  r.realtime.mlockall = false;
  r.realtime.stack_prefaulted = true;
  r.realtime.priority = 80;
  r.link.received = 1000;
  r.link.accepted = 990;
  r.link.corrupt = 1;
  r.link.bad_version = 2;
  r.link.wrong_type = 3;
  r.link.duplicate = 4;
  r.link.late = 5;
  r.link.clock_steps = 1;
  r.timing.cycles = 5000;
  r.timing.deadline_misses = 2;
  r.timing.worst_cycle = 4321;
  r.timing.jitter_histogram[0] = 4000;
  r.timing.jitter_histogram[16] = 1;
  r.timing.late_p50_us = 12.5;
  r.timing.late_p99_us = 80;
  r.timing.jitter_worst_us = 1234.5678;
  r.timing.compute_p99_us = 1e-7;
  r.wall_s = 17.0625;
  r.events_dropped = 7;
  r.limited_cycles = 8;
  r.stale_states = 9;
  ExecutionReport e;
  e.grasped = true;
  e.failed_phase = "manipulate";
  e.failure = "object dropped during manipulation move 5 of 12";
  e.frames = 321;
  e.dropped_frames = 3;
  e.grip_n = 2.5;
  e.phases.push_back({"plan", true, 10.5, 10.75, "Q = 0.77"});
  e.phases.push_back({"manipulate", false, 20, 25.125, "dropped"});
  r.report = e;
  return r;
}

// The committed golden line of tests/data/`name` (rewritten from `got` with VGRASP_WRITE_GOLDEN).
std::string golden(const std::string& name, const std::string& got) {
  const std::string path = std::string(VGRASP_TEST_DATA_DIR) + "/" + name;
  if (std::getenv("VGRASP_WRITE_GOLDEN")) std::ofstream(path, std::ios::binary) << got << "\n";
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in) << "missing " << path;
  std::stringstream want;
  want << in.rdbuf();
  return want.str();
}

TEST(ControllerResultJson, ByteForByteTheCommittedLine) {
  const std::string got = result_json(every_field_set());
  EXPECT_EQ(got + "\n", golden("controller_result.json", got));
}

TEST(ControllerResultJson, NoExecutionKeyWithoutAReport) {
  ControllerResult r = every_field_set();
  r.report.reset();
  const std::string got = result_json(r);
  EXPECT_EQ(got.find("\"execution\""), std::string::npos);
  EXPECT_EQ(got.rfind("{\"exit_code\": 4, ", 0), 0u) << got;
}

BareLoopResult known_bare_loop() {
  BareLoopResult r;
  r.sched_fifo = true;
  r.mlockall = false;
  r.timing.cycles = 60104;
  r.timing.deadline_misses = 55;
  r.timing.stalls = 11;
  r.timing.worst_cycle = 12345678901ULL;
  r.timing.late_p50_us = 34.5;
  r.timing.late_p99_us = 88.71234567;
  r.timing.late_p999_us = 362;
  r.timing.late_worst_us = 10854.25;
  r.timing.jitter_p50_us = 3.5;
  r.timing.jitter_p99_us = 72;
  r.timing.jitter_p999_us = 1e-7;
  r.timing.jitter_worst_us = 10551.125;
  // A bare loop computes nothing: its compute figures are NaN, printed as null.
  r.timing.compute_p50_us = std::numeric_limits<double>::quiet_NaN();
  r.timing.compute_p99_us = std::numeric_limits<double>::quiet_NaN();
  r.timing.jitter_histogram[0] = 40000;
  r.timing.jitter_histogram[7] = 3;
  r.timing.jitter_histogram[16] = 1;
  return r;
}

// The top-level keys of a JSON object, in order.
std::vector<std::string> top_level_keys(const std::string& json) {
  std::vector<std::string> keys;
  int depth = 0;
  for (std::size_t i = 0; i < json.size(); ++i) {
    const char c = json[i];
    if (c == '{' || c == '[') ++depth;
    if (c == '}' || c == ']') --depth;
    if (c != '"') continue;
    std::size_t j = i + 1;
    while (j < json.size() && json[j] != '"') j += json[j] == '\\' ? 2 : 1;
    const std::size_t after = json.find_first_not_of(' ', j + 1);
    if (depth == 1 && after != std::string::npos && json[after] == ':') keys.push_back(json.substr(i + 1, j - i - 1));
    i = j;
  }
  return keys;
}

TEST(BareLoopResultJson, ByteForByteTheCommittedLine) {
  const std::string got = known_bare_loop().to_json();
  EXPECT_EQ(got + "\n", golden("bare_loop_result.json", got));
}

TEST(BareLoopResultJson, ARealRunPrintsTheGoldensKeysInItsOrder) {
  const BareLoopResult r = run_bare_loop(1.0, 0.02, false);
  EXPECT_EQ(r.timing.cycles, 20u);
  EXPECT_FALSE(r.sched_fifo);
  const std::string line = r.to_json();
  EXPECT_EQ(line.rfind("{\"event\": \"bare_loop\", \"sched_fifo\": false, \"mlockall\": false, \"cycles\": 20, ", 0),
            0u)
      << line;
  const std::vector<std::string> keys = top_level_keys(line);
  EXPECT_EQ(keys, top_level_keys(golden("bare_loop_result.json", known_bare_loop().to_json())));
  EXPECT_EQ(keys.size(), 18u) << line;
}

}  // namespace
}  // namespace vgrasp
