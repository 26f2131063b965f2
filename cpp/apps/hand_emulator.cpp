// vgrasp-hand-emulator: the emulated hand controller (driver/emulator.h, docs/emulator.md).
// Serves the MuJoCo plant over UDP in wall-clock time: control on --port, camera on
// --port + 1. Prints {"event": "listening", ...} on standard output once both channels
// are bound, and the stats as one JSON line when it ends.
//
// Exit codes: 0 stopped (SIGINT, SIGTERM, --duration) · 1 internal error (MuJoCo became
// unstable, the system refused a socket) · 2 bad flags, configuration or scene. --die-at
// ends it by SIGKILL.

#include <signal.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <functional>
#include <optional>
#include <string>

#include "apps/cli.h"
#include "core/config.h"
#include "core/errors.h"
#include "driver/emulator.h"
#include "driver/session.h"
#include "sim/trial.h"

namespace {

std::atomic<bool> g_stop{false};

extern "C" void on_signal(int) { g_stop.store(true); }

const char* const kUsage =
    "usage: vgrasp-hand-emulator [options]\n"
    "\n"
    "The emulated hand controller: the MuJoCo plant in wall-clock time behind the wire\n"
    "protocol (docs/protocol.md), control channel on --port, camera on --port + 1.\n";

const char* const kFooter =
    "Exit codes: 0 stopped · 1 internal error (MuJoCo unstable) · 2 bad flags, configuration or scene.";

double parse_real(const std::string& flag, const std::string& v) {
  std::size_t pos = 0;
  double x = 0;
  try {
    x = std::stod(v, &pos);
  } catch (const std::exception&) {
    pos = 0;
  }
  if (pos != v.size() || v.empty() || !std::isfinite(x))
    throw vgrasp::InputError(flag + ": expected a number, got \"" + v + "\"");
  return x;
}

long long parse_int(const std::string& flag, const std::string& v, long long lo, long long hi) {
  std::size_t pos = 0;
  long long x = 0;
  try {
    x = std::stoll(v, &pos);
  } catch (const std::exception&) {
    pos = 0;
  }
  if (pos != v.size() || v.empty()) throw vgrasp::InputError(flag + ": expected an integer, got \"" + v + "\"");
  if (x < lo || x > hi)
    throw vgrasp::InputError(flag + ": expected " + std::to_string(lo) + ".." + std::to_string(hi) + ", got " + v);
  return x;
}

struct Args {
  std::string config_path;
  std::string profile;  ///< realism profile replacing the configuration's ("": keep it)
  vgrasp::EmulatorOptions opt;
  // scene overrides
  std::string object;
  std::optional<double> x_mm, y_mm, yaw_deg;
  std::optional<long long> camera_seed, noise_seed;
  std::string key_file, keygen;
};

/// A number option: `set` receives the value converted by parse_real (its message names the flag).
void real_option(CLI::App& app, const char* name, const char* type_name, const char* help,
                 std::function<void(double)> set) {
  vgrasp::cli::value_option(app, name, type_name, help,
                            [name, set](const std::string& v) { set(parse_real(name, v)); });
}

/// An integer option in lo..hi.
void int_option(CLI::App& app, const char* name, long long lo, long long hi, const char* help,
                std::function<void(long long)> set) {
  vgrasp::cli::value_option(app, name, "N", help,
                            [name, lo, hi, set](const std::string& v) { set(parse_int(name, v, lo, hi)); });
}

/// The configuration, the address, the scene overrides, the run's length and the watchdog.
void define_run_flags(CLI::App& app, Args& a) {
  using vgrasp::cli::value_option;
  vgrasp::EmulatorOptions& o = a.opt;
  value_option(app, "--config", "FILE", "TOML configuration ([simulation], [camera], [scene], [realism] are used)",
               [&a](const std::string& v) { a.config_path = v; });
  value_option(app, "--profile", "NAME", "realism profile of the world: ideal, realistic (default) or harsh",
               [&a](const std::string& v) { a.profile = v; });
  value_option(app, "--host", "ADDR", "IPv4 address to bind (default 127.0.0.1)",
               [&o](const std::string& v) { o.host = v; });
  int_option(app, "--port", 0, 65534, "control port (default 0: any free port; the chosen ports are printed)",
             [&o](long long p) { o.port = static_cast<int>(p); });
  value_option(app, "--object", "NAME", "scene overrides: a paper object ...", [&a](const std::string& v) {
    if (v.empty()) throw vgrasp::InputError("--object: expected a name");
    a.object = v;
  });
  real_option(app, "--x-mm", "X", "... its centroid on the table: x ...", [&a](double x) { a.x_mm = x; });
  real_option(app, "--y-mm", "Y", "... and y ...", [&a](double y) { a.y_mm = y; });
  real_option(app, "--yaw-deg", "D", "... its yaw ...", [&a](double d) { a.yaw_deg = d; });
  int_option(app, "--camera-seed", 0, 2147483647, "... the camera's draw ...",
             [&a](long long n) { a.camera_seed = n; });
  int_option(app, "--noise-seed", 0, 2147483647, "... and the noise", [&a](long long n) { a.noise_seed = n; });
  real_option(app, "--duration", "S", "run S seconds (default 0: until SIGINT/SIGTERM)",
              [&o](double s) { o.duration_s = s; });
  real_option(app, "--command-timeout-ms", "MS", "command watchdog (default 50)",
              [&o](double ms) { o.command_timeout_s = ms * 1e-3; });
  value_option(app, "--watchdog-hold", "WHAT",
               "what the watchdog holds: setpoints (the last ones, default) or measured", [&o](const std::string& v) {
                 if (v == "setpoints") {
                   o.watchdog_hold = vgrasp::WatchdogHold::Setpoints;
                 } else if (v == "measured") {
                   o.watchdog_hold = vgrasp::WatchdogHold::Measured;
                 } else {
                   throw vgrasp::InputError("--watchdog-hold: expected setpoints or measured, got \"" + v + "\"");
                 }
               });
  real_option(app, "--command-max-age-ms", "MS",
              "commands delivered this much slower than the fastest are late (default 0: off)",
              [&o](double ms) { o.command_max_age_s = ms * 1e-3; });
  int_option(app, "--max-catchup", 0, 1000000, "late steps run back to back at most (default 50); the rest are skipped",
             [&o](long long n) { o.max_catchup_steps = static_cast<int>(n); });
}

/// The link's faults, the emulator's own failures, the log and the key.
void define_fault_flags(CLI::App& app, Args& a) {
  using vgrasp::cli::flag;
  using vgrasp::cli::value_option;
  vgrasp::EmulatorOptions& o = a.opt;
  vgrasp::FaultRates& fo = o.faults;
  real_option(app, "--loss", "R", "faults on the outgoing states, rates 0..1: loss ...",
              [&fo](double r) { fo.loss = r; });
  real_option(app, "--delay", "R", "... delay (by --delay-ms) ...", [&fo](double r) { fo.delay = r; });
  real_option(app, "--delay-ms", "D", "... how long (default 10) ...", [&fo](double d) { fo.delay_ms = d; });
  real_option(app, "--duplicate", "R", "... duplicates ...", [&fo](double r) { fo.duplicate = r; });
  real_option(app, "--reorder", "R", "... reordering ...", [&fo](double r) { fo.reorder = r; });
  real_option(app, "--corrupt", "R", "... and corruption", [&fo](double r) { fo.corrupt = r; });
  flag(app, "--faults-both-ways", "loss and corruption also on incoming commands (default)",
       [&o] { o.faults_both_ways = true; });
  flag(app, "--faults-one-way", "faults on the outgoing states only", [&o] { o.faults_both_ways = false; });
  flag(app, "--camera-faults", "the same faults on the camera's chunks too (default off)",
       [&o] { o.camera_faults = true; });
  int_option(app, "--fault-seed", 0, 9223372036854775807LL, "seed of the fault draws (default 1)",
             [&o](long long n) { o.fault_seed = static_cast<std::uint64_t>(n); });
  real_option(app, "--stall-at", "S", "stop stepping and sending for --stall-ms, S s after the first command",
              [&o](double s) {
                if (s < 0) throw vgrasp::InputError("--stall-at: expected >= 0 s");
                o.stall_at_s = s;
              });
  real_option(app, "--stall-ms", "D", "... D ms (goes with --stall-at)", [&o](double d) { o.stall_s = d * 1e-3; });
  real_option(app, "--die-at", "S", "die (SIGKILL) S s after the first command", [&o](double s) {
    if (s < 0) throw vgrasp::InputError("--die-at: expected >= 0 s");
    o.die_at_s = s;
  });
  value_option(app, "--log", "FILE", "JSON-lines event log (\"-\": standard error)",
               [&o](const std::string& v) { o.log_path = v; });
  value_option(app, "--key", "FILE", "the shared key (64 hex digits, mode 0600) both ends must hold",
               [&a](const std::string& v) { a.key_file = v; });
  flag(app, "--insecure", "no key file: the all-zero key everyone knows (lab debugging only)",
       [&o] { o.insecure = true; });
  value_option(app, "--keygen", "FILE", "write a fresh random key to FILE (mode 0600, never overwritten) and exit",
               [&a](const std::string& v) { a.keygen = v; });
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"", "vgrasp-hand-emulator"};
  vgrasp::cli::apply_conventions(app, kUsage);
  app.footer(kFooter);
  Args a;
  define_run_flags(app, a);
  app.option_defaults()->group("Faults, failures, log and key");
  define_fault_flags(app, a);
  try {
    if (vgrasp::cli::parse(app, argc, argv) == vgrasp::cli::Parsed::Help) {
      std::fputs(app.help().c_str(), stdout);
      return 0;
    }
    if ((app.count("--stall-at") > 0) != (app.count("--stall-ms") > 0))
      throw vgrasp::InputError("--stall-at and --stall-ms go together");
    if (!a.keygen.empty()) {
      vgrasp::write_key_file(a.keygen);
      std::fprintf(stderr, "vgrasp-hand-emulator: wrote a new key to %s (mode 0600)\n", a.keygen.c_str());
      return 0;
    }
    vgrasp::Config cfg = a.config_path.empty() ? vgrasp::Config::from_toml_string("", "<defaults>", a.profile)
                                               : vgrasp::Config::from_toml_file(a.config_path, a.profile);
    if (!a.object.empty()) cfg.scene.object = a.object;
    if (a.x_mm) cfg.scene.x_mm = *a.x_mm;
    if (a.y_mm) cfg.scene.y_mm = *a.y_mm;
    if (a.yaw_deg) cfg.scene.yaw_deg = *a.yaw_deg;
    if (a.camera_seed) cfg.scene.camera_seed = static_cast<int>(*a.camera_seed);
    if (a.noise_seed) cfg.scene.noise_seed = static_cast<int>(*a.noise_seed);
    cfg.validate();  // the overrides' ranges, named by key

    // A signal during the set-up ends the run before its first step.
    struct sigaction sa {};
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = 0;
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);

    vgrasp::EmulatorOptions opt = a.opt;
    opt.die_exits_process = true;
    opt.key = vgrasp::resolve_link_key(a.key_file, opt.insecure, "");  // main() names the program
    if (opt.insecure)
      std::fprintf(stderr,
                   "vgrasp-hand-emulator: WARNING: --insecure: the link is not authenticated; any local "
                   "process can drive this hand (lab debugging only)\n");
    vgrasp::HandEmulator emu(cfg, vgrasp::scene_trial(cfg.scene), opt);

    std::printf("{\"event\": \"listening\", \"host\": \"%s\", \"control_port\": %d, \"camera_port\": %d}\n",
                opt.host.c_str(), emu.control_port(), emu.camera_port());
    std::fflush(stdout);

    int rc = 0;
    try {
      emu.run(g_stop);
    } catch (const vgrasp::Error& e) {
      std::fprintf(stderr, "vgrasp-hand-emulator: %s\n", e.what());
      rc = 1;
    }
    const std::string stats = vgrasp::emulator_stats_json(emu.stats());
    std::printf("{\"event\": \"stats\", %s\n", stats.substr(1).c_str());
    std::fflush(stdout);
    return rc;
  } catch (const vgrasp::InputError& e) {
    std::fprintf(stderr, "vgrasp-hand-emulator: %s\n", e.what());
    return 2;
  } catch (const vgrasp::ConfigError& e) {
    std::fprintf(stderr, "vgrasp-hand-emulator: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vgrasp-hand-emulator: %s\n", e.what());
    return 1;
  }
}
