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
#include <iostream>
#include <string>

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
    "protocol (docs/protocol.md), control channel on --port, camera on --port + 1.\n"
    "\n"
    "  --config FILE             TOML configuration ([simulation], [camera], [scene], [realism] are used)\n"
    "  --profile NAME            realism profile of the world: ideal, realistic (default) or harsh\n"
    "  --host ADDR               IPv4 address to bind (default 127.0.0.1)\n"
    "  --port P                  control port (default 0: any free port; the chosen ports are printed)\n"
    "  --object NAME             scene overrides: a paper object ...\n"
    "  --x-mm X --y-mm Y         ... its centroid on the table ...\n"
    "  --yaw-deg D               ... its yaw ...\n"
    "  --camera-seed N --noise-seed N   ... the camera's draw and the noise\n"
    "  --duration S              run S seconds (default 0: until SIGINT/SIGTERM)\n"
    "  --command-timeout-ms MS   command watchdog (default 50)\n"
    "  --watchdog-hold WHAT      what the watchdog holds: setpoints (the last ones, default) or measured\n"
    "  --command-max-age-ms MS   commands delivered this much slower than the fastest are late (default 0: off)\n"
    "  --max-catchup N           late steps run back to back at most (default 50); the rest are skipped\n"
    "  --loss R --delay R --delay-ms D --duplicate R --reorder R --corrupt R\n"
    "                            faults on the outgoing states, rates 0..1 (delay-ms default 10)\n"
    "  --faults-both-ways        loss and corruption also on incoming commands (default)\n"
    "  --faults-one-way          faults on the outgoing states only\n"
    "  --camera-faults           the same faults on the camera's chunks too (default off)\n"
    "  --fault-seed N            seed of the fault draws (default 1)\n"
    "  --stall-at S --stall-ms D stop stepping and sending for D ms, S s after the first command\n"
    "  --die-at S                die (SIGKILL) S s after the first command\n"
    "  --log FILE                JSON-lines event log (\"-\": standard error)\n"
    "  --key FILE                the shared key (64 hex digits, mode 0600) both ends must hold\n"
    "  --insecure                no key file: the all-zero key everyone knows (lab debugging only)\n"
    "  --keygen FILE             write a fresh random key to FILE (mode 0600, never overwritten) and exit\n"
    "  --help                    this text\n"
    "\n"
    "Exit codes: 0 stopped · 1 internal error (MuJoCo unstable) · 2 bad flags, configuration or scene.\n";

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
  if (pos != v.size() || v.empty())
    throw vgrasp::InputError(flag + ": expected an integer, got \"" + v + "\"");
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
  bool has_x = false, has_y = false, has_yaw = false, has_cam = false, has_noise = false;
  double x_mm = 0, y_mm = 0, yaw_deg = 0;
  long long camera_seed = 0, noise_seed = 0;
  bool help = false;
  std::string key_file, keygen;
};

Args parse_args(int argc, char** argv) {
  Args a;
  bool has_stall_at = false, has_stall_ms = false;
  for (int i = 1; i < argc; ++i) {
    std::string flag = argv[i];
    std::string value;
    bool has_inline = false;
    if (flag.rfind("--", 0) == 0) {
      const std::size_t eq = flag.find('=');
      if (eq != std::string::npos) {
        value = flag.substr(eq + 1);
        flag = flag.substr(0, eq);
        has_inline = true;
      }
    }
    auto next = [&]() -> std::string {
      if (has_inline) return value;
      if (i + 1 >= argc) throw vgrasp::InputError(flag + ": expected a value");
      return argv[++i];
    };
    auto no_value = [&]() {
      if (has_inline) throw vgrasp::InputError(flag + ": takes no value");
    };
    vgrasp::EmulatorOptions& o = a.opt;
    if (flag == "--help" || flag == "-h") {
      a.help = true;
    } else if (flag == "--config") {
      a.config_path = next();
    } else if (flag == "--profile") {
      a.profile = next();
    } else if (flag == "--host") {
      o.host = next();
    } else if (flag == "--port") {
      o.port = static_cast<int>(parse_int(flag, next(), 0, 65534));
    } else if (flag == "--object") {
      a.object = next();
      if (a.object.empty()) throw vgrasp::InputError("--object: expected a name");
    } else if (flag == "--x-mm") {
      a.x_mm = parse_real(flag, next());
      a.has_x = true;
    } else if (flag == "--y-mm") {
      a.y_mm = parse_real(flag, next());
      a.has_y = true;
    } else if (flag == "--yaw-deg") {
      a.yaw_deg = parse_real(flag, next());
      a.has_yaw = true;
    } else if (flag == "--camera-seed") {
      a.camera_seed = parse_int(flag, next(), 0, 2147483647);
      a.has_cam = true;
    } else if (flag == "--noise-seed") {
      a.noise_seed = parse_int(flag, next(), 0, 2147483647);
      a.has_noise = true;
    } else if (flag == "--duration") {
      o.duration_s = parse_real(flag, next());
    } else if (flag == "--command-timeout-ms") {
      o.command_timeout_s = parse_real(flag, next()) * 1e-3;
    } else if (flag == "--watchdog-hold") {
      const std::string v = next();
      if (v == "setpoints") o.watchdog_hold = vgrasp::WatchdogHold::Setpoints;
      else if (v == "measured") o.watchdog_hold = vgrasp::WatchdogHold::Measured;
      else throw vgrasp::InputError("--watchdog-hold: expected setpoints or measured, got \"" + v + "\"");
    } else if (flag == "--command-max-age-ms") {
      o.command_max_age_s = parse_real(flag, next()) * 1e-3;
    } else if (flag == "--max-catchup") {
      o.max_catchup_steps = static_cast<int>(parse_int(flag, next(), 0, 1000000));
    } else if (flag == "--loss") {
      o.faults.loss = parse_real(flag, next());
    } else if (flag == "--delay") {
      o.faults.delay = parse_real(flag, next());
    } else if (flag == "--delay-ms") {
      o.faults.delay_ms = parse_real(flag, next());
    } else if (flag == "--duplicate") {
      o.faults.duplicate = parse_real(flag, next());
    } else if (flag == "--reorder") {
      o.faults.reorder = parse_real(flag, next());
    } else if (flag == "--corrupt") {
      o.faults.corrupt = parse_real(flag, next());
    } else if (flag == "--faults-both-ways") {
      no_value();
      o.faults_both_ways = true;
    } else if (flag == "--faults-one-way") {
      no_value();
      o.faults_both_ways = false;
    } else if (flag == "--camera-faults") {
      no_value();
      o.camera_faults = true;
    } else if (flag == "--fault-seed") {
      o.fault_seed = static_cast<std::uint64_t>(parse_int(flag, next(), 0, 9223372036854775807LL));
    } else if (flag == "--stall-at") {
      o.stall_at_s = parse_real(flag, next());
      if (o.stall_at_s < 0) throw vgrasp::InputError("--stall-at: expected >= 0 s");
      has_stall_at = true;
    } else if (flag == "--stall-ms") {
      o.stall_s = parse_real(flag, next()) * 1e-3;
      has_stall_ms = true;
    } else if (flag == "--die-at") {
      o.die_at_s = parse_real(flag, next());
      if (o.die_at_s < 0) throw vgrasp::InputError("--die-at: expected >= 0 s");
    } else if (flag == "--log") {
      o.log_path = next();
    } else if (flag == "--key") {
      a.key_file = next();
    } else if (flag == "--keygen") {
      a.keygen = next();
    } else if (flag == "--insecure") {
      no_value();
      o.insecure = true;
    } else {
      throw vgrasp::InputError("unknown option \"" + flag + "\" (see --help)");
    }
  }
  if (has_stall_at != has_stall_ms) throw vgrasp::InputError("--stall-at and --stall-ms go together");
  return a;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Args a = parse_args(argc, argv);
    if (a.help) {
      std::fputs(kUsage, stdout);
      return 0;
    }
    if (!a.keygen.empty()) {
      vgrasp::write_key_file(a.keygen);
      std::fprintf(stderr, "vgrasp-hand-emulator: wrote a new key to %s (mode 0600)\n", a.keygen.c_str());
      return 0;
    }
    vgrasp::Config cfg = a.config_path.empty() ? vgrasp::Config::from_toml_string("", "<defaults>", a.profile)
                                                : vgrasp::Config::from_toml_file(a.config_path, a.profile);
    if (!a.object.empty()) cfg.scene.object = a.object;
    if (a.has_x) cfg.scene.x_mm = a.x_mm;
    if (a.has_y) cfg.scene.y_mm = a.y_mm;
    if (a.has_yaw) cfg.scene.yaw_deg = a.yaw_deg;
    if (a.has_cam) cfg.scene.camera_seed = static_cast<int>(a.camera_seed);
    if (a.has_noise) cfg.scene.noise_seed = static_cast<int>(a.noise_seed);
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
    opt.key = vgrasp::resolve_link_key(a.key_file, opt.insecure, "vgrasp-hand-emulator");
    if (opt.insecure)
      std::fprintf(stderr, "vgrasp-hand-emulator: WARNING: --insecure: the link is not authenticated; any local "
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
