// vgrasp-controller: the embedded controller. Runs the whole system -- camera frames, the
// plan, the execution -- against the driver its configuration names, logs events as
// JSON lines, prints its result as one JSON line, and exits with the README's codes:
// 0 success, 1 internal error, 2 bad input, 3 no feasible grasp, 4 execution failed,
// 5 safety stop, 6 refused to run without real-time guarantees it was told to require.
#include "driver/controller.h"

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "apps/cli.h"
#include "core/config.h"
#include "core/errors.h"

namespace {

const char* const kUsage =
    "usage: vgrasp-controller [--config FILE] [--profile ideal|realistic|harsh] [--driver sim|udp://HOST:PORT]\n"
    "                         [--log FILE|-]\n"
    "                         [--idle SECONDS] [--no-fifo] [--require-realtime] [--link-timeout-ms MS]\n"
    "                         [--tolerate-host-stalls] [--bench-without-safety-layer] [--key FILE | --insecure]\n"
    "       vgrasp-controller --bare-loop SECONDS [--no-fifo] [--period-ms MS]\n"
    "\n"
    "Runs a grasp (the [execution] strategy) against the configured driver. --idle holds the\n"
    "hand for SECONDS instead (a loop benchmark); --bare-loop measures a bare clock_nanosleep\n"
    "loop. The flags override the configuration's [driver] keys.\n";

const char* const kFooter =
    "The result is printed as one JSON line; the exit code says how it went\n"
    "(0 ok, 1 internal, 2 input, 3 no feasible grasp, 4 execution failed, 5 safety stop,\n"
    "6 refused without real-time guarantees). A udp:// driver needs the hand controller's\n"
    "shared key: --key FILE (driver.key_file), or --insecure (driver.insecure; lab debugging\n"
    "only: the all-zero key everyone knows).";

[[noreturn]] void usage_error(const CLI::App& app, const std::string& msg) {
  std::fprintf(stderr, "vgrasp-controller: %s\n%s", msg.c_str(), app.help().c_str());
  std::exit(vgrasp::kExitInput);
}

double number(const std::string& flag, const std::string& text) {
  const char* v = text.c_str();
  char* end = nullptr;
  const double x = std::strtod(v, &end);
  if (end == v || *end != '\0' || !(x == x)) throw vgrasp::InputError(flag + " expects a number, got \"" + text + "\"");
  return x;
}

struct Flags {
  std::string config_path, driver, log, key_file, profile;
  double idle = 0, bare = 0, period_ms = 1.0, link_timeout = -1;
  bool no_fifo = false, require_rt = false, tolerate_stalls = false, no_safety = false, insecure = false;
};

/// The flags on `app` (which prints the help), written into `f` as they are parsed.
void define_flags(CLI::App& app, Flags& f) {
  using vgrasp::cli::flag;
  using vgrasp::cli::value_option;
  auto text = [&app](const char* name, const char* type_name, const char* help, std::string& out) {
    value_option(app, name, type_name, help, [&out](const std::string& v) { out = v; });
  };
  auto real = [&app](const char* name, const char* type_name, const char* help, double& out) {
    value_option(app, name, type_name, help, [name, &out](const std::string& v) { out = number(name, v); });
  };
  text("--config", "FILE", "TOML configuration (default: the built-in defaults)", f.config_path);
  text("--profile", "NAME",
       "realism profile of the sim driver's world:\nideal, realistic (the configuration's default) or harsh",
       f.profile);
  text("--driver", "URL", "driver.driver: sim (in-process, lockstep) or udp://HOST:PORT", f.driver);
  text("--log", "FILE", "driver.log: JSON-lines event log (\"-\": standard error)", f.log);
  real("--idle", "SECONDS", "hold the hand for SECONDS (0..86400) instead of grasping:\na loop benchmark", f.idle);
  real("--bare-loop", "SECONDS", "measure a bare clock_nanosleep loop for SECONDS\n(no configuration is read)", f.bare);
  real("--period-ms", "MS", "with --bare-loop: its period (default 1)", f.period_ms);
  real("--link-timeout-ms", "MS", "driver.link_timeout_ms: the hand's silence that stops it\n(a safety stop)",
       f.link_timeout);
  text("--key", "FILE", "driver.key_file: the hand controller's shared key (mode 0600)", f.key_file);
  flag(app, "--insecure", "driver.insecure: no key file, the all-zero key everyone knows\n(lab debugging only)",
       [&f] { f.insecure = true; });
  flag(app, "--no-fifo", "driver.sched_fifo = false: no SCHED_FIFO for the loop", [&f] { f.no_fifo = true; });
  flag(app, "--require-realtime", "driver.require_realtime: refuse to run (exit 6) without SCHED_FIFO\nand mlockall",
       [&f] { f.require_rt = true; });
  flag(app, "--tolerate-host-stalls",
       "an overrun budget for a virtual machine whose host stalls it for tens\n"
       "of milliseconds (stalls up to 1 s, 63 late cycles a second; docs/driver.md)",
       [&f] { f.tolerate_stalls = true; });
  flag(app, "--bench-without-safety-layer",
       "with --idle only: leave the command limits and monitors out,\nto measure their cost",
       [&f] { f.no_safety = true; });
}

}  // namespace

int main(int argc, char** argv) {
  using namespace vgrasp;
  CLI::App app{"", "vgrasp-controller"};
  cli::apply_conventions(app, kUsage);
  app.footer(kFooter);
  Flags f;
  define_flags(app, f);
  try {
    if (cli::parse(app, argc, argv) == cli::Parsed::Help) {
      std::printf("%s", app.help().c_str());
      return 0;
    }
  } catch (const InputError& e) {
    usage_error(app, e.what());
  }
  try {
    if (f.bare > 0) {
      std::printf("%s\n", run_bare_loop(f.period_ms, f.bare, !f.no_fifo).to_json().c_str());
      return kExitOk;
    }
    // The realism profile of the sim driver's world (default: the configuration's, realistic).
    Config cfg = f.config_path.empty() ? Config::from_toml_string("", "<defaults>", f.profile)
                                       : Config::from_toml_file(f.config_path, f.profile);
    if (!f.driver.empty()) cfg.driver.driver = f.driver;
    if (!f.log.empty()) cfg.driver.log = f.log;
    if (f.no_fifo) cfg.driver.sched_fifo = false;
    if (f.require_rt) cfg.driver.require_realtime = true;
    if (f.link_timeout > 0) cfg.driver.link_timeout_ms = f.link_timeout;
    if (f.tolerate_stalls) {
      // This kind of virtual machine: the host takes the processors away for tens of
      // milliseconds several times a minute (up to a few hundred now and then).
      cfg.driver.overrun_max_stall_ms = 1000;
      cfg.driver.overrun_max_late = 63;
      cfg.driver.overrun_window_ms = 1000;
    }
    if (f.no_safety && !(f.idle > 0)) usage_error(app, "--bench-without-safety-layer needs --idle");
    if (!f.key_file.empty()) cfg.driver.key_file = f.key_file;
    if (f.insecure) {
      cfg.driver.insecure = true;
      std::fprintf(stderr,
                   "vgrasp-controller: WARNING: --insecure: the link is not authenticated (lab debugging only)\n");
    }
    if (f.idle < 0 || f.idle > 86400) usage_error(app, "--idle expects 0..86400 seconds");
    cfg.validate();
    ControllerOptions opt;
    opt.idle_s = f.idle;
    opt.bench_without_safety_layer = f.no_safety;
    if (f.idle > 0) opt.timing_samples = static_cast<std::size_t>(f.idle * 1e3 / cfg.driver.period_ms) + 16;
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
