// vgrasp-controller: the embedded controller. Runs the whole system -- camera frames, the
// plan, the execution -- against the driver its configuration names, logs events as
// JSON lines, prints its result as one JSON line, and exits with the README's codes:
// 0 success, 1 internal error, 2 bad input, 3 no feasible grasp, 4 execution failed,
// 5 safety stop, 6 refused to run without real-time guarantees it was told to require.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>

#include "core/config.h"
#include "core/errors.h"
#include "driver/controller.h"

namespace {

const char* kUsage =
    "usage: vgrasp-controller [--config FILE] [--profile ideal|realistic|harsh] [--driver sim|udp://HOST:PORT]\n"
    "                         [--log FILE|-]\n"
    "                         [--idle SECONDS] [--no-fifo] [--require-realtime] [--link-timeout-ms MS]\n"
    "                         [--tolerate-host-stalls] [--bench-without-safety-layer] [--key FILE | --insecure]\n"
    "       vgrasp-controller --bare-loop SECONDS [--no-fifo] [--period-ms MS]\n"
    "\n"
    "Runs a grasp (the [execution] strategy) against the configured driver. --idle holds the\n"
    "hand for SECONDS instead (a loop benchmark); --bare-loop measures a bare clock_nanosleep\n"
    "loop. --tolerate-host-stalls sets an overrun budget for a virtual machine whose host\n"
    "stalls it for tens of milliseconds (docs/driver.md); --bench-without-safety-layer (with\n"
    "--idle only) leaves the command limits and monitors out, to measure their cost.\n"
    "The result is printed as one JSON line; the exit code says how it went\n"
    "(0 ok, 1 internal, 2 input, 3 no feasible grasp, 4 execution failed, 5 safety stop,\n"
    "6 refused without real-time guarantees). A udp:// driver needs the hand controller's\n"
    "shared key: --key FILE (driver.key_file), or --insecure (driver.insecure; lab debugging\n"
    "only: the all-zero key everyone knows).\n";

[[noreturn]] void usage_error(const std::string& msg) {
  std::fprintf(stderr, "vgrasp-controller: %s\n%s", msg.c_str(), kUsage);
  std::exit(vgrasp::kExitInput);
}

double number(const std::string& flag, const char* v) {
  char* end = nullptr;
  const double x = std::strtod(v, &end);
  if (end == v || *end != '\0' || !(x == x)) usage_error(flag + " expects a number, got \"" + v + "\"");
  return x;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace vgrasp;
  std::string config_path, driver, log, key_file, profile;
  double idle = 0, bare = 0, period_ms = 1.0, link_timeout = -1;
  bool no_fifo = false, require_rt = false, tolerate_stalls = false, no_safety = false, insecure = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> const char* {
      if (i + 1 >= argc) usage_error(a + " expects a value");
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      std::printf("%s", kUsage);
      return 0;
    } else if (a == "--config") {
      config_path = value();
    } else if (a == "--profile") {
      profile = value();
    } else if (a == "--driver") {
      driver = value();
    } else if (a == "--log") {
      log = value();
    } else if (a == "--idle") {
      idle = number(a, value());
    } else if (a == "--bare-loop") {
      bare = number(a, value());
    } else if (a == "--period-ms") {
      period_ms = number(a, value());
    } else if (a == "--link-timeout-ms") {
      link_timeout = number(a, value());
    } else if (a == "--key") {
      key_file = value();
    } else if (a == "--insecure") {
      insecure = true;
    } else if (a == "--no-fifo") {
      no_fifo = true;
    } else if (a == "--require-realtime") {
      require_rt = true;
    } else if (a == "--tolerate-host-stalls") {
      tolerate_stalls = true;
    } else if (a == "--bench-without-safety-layer") {
      no_safety = true;
    } else {
      usage_error("unknown argument \"" + a + "\"");
    }
  }
  try {
    if (bare > 0) {
      std::printf("%s\n", run_bare_loop(period_ms, bare, !no_fifo).c_str());
      return kExitOk;
    }
    // The realism profile of the sim driver's world (default: the configuration's, realistic).
    Config cfg = config_path.empty() ? Config::from_toml_string("", "<defaults>", profile)
                                     : Config::from_toml_file(config_path, profile);
    if (!driver.empty()) cfg.driver.driver = driver;
    if (!log.empty()) cfg.driver.log = log;
    if (no_fifo) cfg.driver.sched_fifo = false;
    if (require_rt) cfg.driver.require_realtime = true;
    if (link_timeout > 0) cfg.driver.link_timeout_ms = link_timeout;
    if (tolerate_stalls) {
      // This kind of virtual machine: the host takes the processors away for tens of
      // milliseconds several times a minute (up to a few hundred now and then).
      cfg.driver.overrun_max_stall_ms = 1000;
      cfg.driver.overrun_max_late = 63;
      cfg.driver.overrun_window_ms = 1000;
    }
    if (no_safety && !(idle > 0)) usage_error("--bench-without-safety-layer needs --idle");
    if (!key_file.empty()) cfg.driver.key_file = key_file;
    if (insecure) {
      cfg.driver.insecure = true;
      std::fprintf(stderr, "vgrasp-controller: WARNING: --insecure: the link is not authenticated (lab debugging only)\n");
    }
    if (idle < 0 || idle > 86400) usage_error("--idle expects 0..86400 seconds");
    cfg.validate();
    ControllerOptions opt;
    opt.idle_s = idle;
    opt.bench_without_safety_layer = no_safety;
    if (idle > 0) opt.timing_samples = static_cast<std::size_t>(idle * 1e3 / cfg.driver.period_ms) + 16;
    const ControllerResult r = run_controller(cfg, opt);
    std::printf("%s\n", result_json(r).c_str());
    std::fflush(stdout);
    std::fprintf(stderr, "vgrasp-controller: %s%s%s\n", r.outcome.c_str(), r.reason.empty() ? "" : ": ",
                 r.reason.c_str());
    return r.exit_code;
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "vgrasp-controller: %s\n", e.what());
    return kExitInput;
  } catch (const InputError& e) {
    std::fprintf(stderr, "vgrasp-controller: %s\n", e.what());
    return kExitInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vgrasp-controller: internal error: %s\n", e.what());
    return kExitInternal;
  }
}
