// The controller's result line (what vgrasp-controller prints last, what Python's
// ControllerResult.to_json() returns) stays byte for byte what it is: a result with every
// field set is written and compared with tests/data/controller_result.json. Changing the
// format on purpose means regenerating that file (VGRASP_WRITE_GOLDEN=1) and saying why.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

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

TEST(ControllerResultJson, ByteForByteTheCommittedLine) {
  const std::string got = result_json(every_field_set());
  const std::string path = std::string(VGRASP_TEST_DATA_DIR) + "/controller_result.json";
  if (std::getenv("VGRASP_WRITE_GOLDEN")) std::ofstream(path, std::ios::binary) << got << "\n";
  std::ifstream in(path, std::ios::binary);
  ASSERT_TRUE(in) << "missing " << path;
  std::stringstream want;
  want << in.rdbuf();
  EXPECT_EQ(got + "\n", want.str());
}

TEST(ControllerResultJson, NoExecutionKeyWithoutAReport) {
  ControllerResult r = every_field_set();
  r.report.reset();
  const std::string got = result_json(r);
  EXPECT_EQ(got.find("\"execution\""), std::string::npos);
  EXPECT_EQ(got.rfind("{\"exit_code\": 4, ", 0), 0u) << got;
}

}  // namespace
}  // namespace vgrasp
