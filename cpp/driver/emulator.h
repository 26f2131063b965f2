// The emulated hand controller: the MuJoCo plant of sim/plant.h served like the servo
// electronics of a real hand -- in wall-clock time, one physics step per period, speaking
// the wire protocol (driver/protocol.h, docs/protocol.md) over UDP. The executable
// vgrasp-hand-emulator (cpp/apps/hand_emulator.cpp) wraps it; tests run it in a thread.
// docs/emulator.md describes its behaviour, flags and log.
//
// Channels (same host): control on `port` (commands in, states out), camera on port + 1
// (FrameRequest in, the frame in chunks out; driver/camera_link.h).
//
// Threads: run() is the physics thread (it owns the plant); a camera thread started by
// run() answers frame requests, rendering a snapshot of the scene that the physics thread
// publishes after every step (a mutex-protected copy of plain data: no allocation in the
// physics loop, no rendering in it).
//
// Physics thread, each step due at T (absolute sleeps to T on the Clock):
//   1. drain every pending datagram: through the command link's faults (loss and
//      corruption, when faults_both_ways). A Hello under the long-term key, new (its
//      nonce not seen before) and from the pinned controller or while no session is alive
//      (none yet, or the watchdog holds), is answered with a HelloAck: a pending session.
//      A Command is decoded under the key of the session of its sender (the pinned
//      controller's, or the pending one's: its first valid command pins that sender and
//      starts the filter afresh), then judged by a wire::SequenceFilter; only accepted
//      commands act, the newest one wins. Anything else -- from any other source, forged,
//      replayed, another version -- changes nothing and gets no answer. States go to the
//      pinned controller only;
//   2. apply it: Run -> joint set-points and lift from the command; Open -> likewise (the
//      controller sends the open posture); Hold -> the joints' set-points become their
//      measured positions at the moment the Hold began, the lift set-point stays;
//   3. command watchdog: no accepted command for command_timeout_s of the emulator's own
//      time awake (a wake-up adds the time since the previous one, at most two periods:
//      the emulator's own stalls do not count against the controller) -> it holds on its
//      own (kStatusWatchdogHold) until a command is accepted again (WatchdogHold says
//      what it holds);
//   4. one Plant::step(); then a wire::State to the controller (none before its first
//      command), through the state link's faults.
// Late wake-ups: a step that runs one period or more after its due time ran late; the
// missed steps are run back to back (catch-up) up to max_catchup_steps, beyond which the
// rest are skipped (the time base moves) and counted. Late steps' states carry
// kStatusStepLate.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

#include "core/config.h"
#include "driver/clock.h"
#include "driver/fault.h"
#include "driver/link.h"
#include "driver/protocol.h"
#include "sim/trial.h"

namespace vgrasp {

/// What the emulator's own command watchdog holds.
enum class WatchdogHold {
  Setpoints,  ///< the last applied set-points stay (the hand goes nowhere new and keeps its grip)
  Measured,   ///< like Mode::Hold: set-points become the measured joint positions
};

struct EmulatorOptions {
  std::string host = "127.0.0.1";   ///< IPv4 address to bind (both channels)
  int port = 0;                     ///< control channel; 0: any free port (camera: the chosen one + 1)
  double command_timeout_s = 0.05;  ///< command watchdog
  WatchdogHold watchdog_hold = WatchdogHold::Setpoints;
  double command_max_age_s = 0;  ///< SequenceFilter age limit for commands; 0: off (see docs/emulator.md)
  FaultRates faults;             ///< applied to outgoing states
  bool faults_both_ways = true;  ///< loss and corruption also to incoming commands
  bool camera_faults = false;    ///< the same rates applied to the camera's chunks
  std::uint64_t fault_seed = 1;
  double stall_at_s = -1;         ///< < 0: none; else after the first accepted command
  double stall_s = 0;             ///< length of the injected stall
  double die_at_s = -1;           ///< < 0: none; else after the first accepted command
  bool die_exits_process = true;  ///< dying kills the process (SIGKILL); false: run() returns (tests)
  double duration_s = 0;          ///< 0: until `stop`
  int max_catchup_steps = 50;     ///< late steps run back to back at most; the rest are skipped
  std::string log_path;           ///< JSON-lines events; "" none, "-" standard error
  wire::MacKey key{};             ///< the long-term key (session::resolve_link_key)
  bool insecure = false;          ///< the key is the all-zero one (--insecure): logged loudly

  /// Throws InputError naming the first bad option.
  void validate() const;
};

struct EmulatorStats {
  std::uint64_t steps = 0;                          ///< physics steps run
  std::uint64_t late_steps = 0;                     ///< of them, run one period or more after their due time
  std::uint64_t skipped_steps = 0;                  ///< due but not run (catch-up bound exceeded; the time base moved)
  std::uint64_t late_wakeups = 0;                   ///< wake-ups that needed a catch-up
  std::uint64_t stalls = 0;                         ///< injected stalls
  std::int64_t worst_wake_late_ns = 0;              ///< worst lateness of a wake-up behind its due time
  std::int64_t step_ns_total = 0, step_ns_max = 0;  ///< wall time of Plant::step()
  std::int64_t tick_ns_total = 0, tick_ns_max = 0;  ///< wall time of a whole step (I/O included)
  std::uint64_t states_sent = 0;                    ///< offered to the state link
  std::uint64_t watchdog_holds = 0;                 ///< times the watchdog took over
  std::uint64_t mode_changes = 0;
  std::uint64_t controller_changes = 0;  ///< a new pinned controller (a session from a new sender)
  std::uint64_t hellos_answered = 0;     ///< Hellos answered with a HelloAck
  std::uint64_t hellos_ignored =
      0;                          ///< authentic Hellos not answered: replayed, or another sender while a session lives
  std::uint64_t foreign = 0;      ///< datagrams from a sender with no session (not the pinned or pending one): ignored
  std::uint64_t sessions = 0;     ///< sessions pinned
  wire::LinkCounters commands{};  ///< SequenceFilter verdicts, over all controllers
  FaultCounters state_faults{}, command_faults{}, camera_faults{};
  std::uint64_t frame_requests = 0, frames_sent = 0, frames_dropped = 0;  ///< dropped: the camera's fault
  std::uint64_t frame_requests_ignored = 0;  ///< camera datagrams not answered (no session, forged, replayed, foreign)
  bool died = false;                         ///< the die_at fault ended run() (die_exits_process false)
  bool unstable = false;
  double hand_time_s = 0;
  double object_z_mm = 0;  ///< the truth: the object's height (its pose's z) above the table, mm
};

class HandEmulator {
 public:
  /// Builds the world of `scene` (make_world) and binds both channels. `clock`: the
  /// physics thread's time (nullptr: CLOCK_MONOTONIC); it must outlive the emulator.
  /// Throws InputError (bad options, scene or address), ConfigError (bad configuration)
  /// or Error (a port the system refused).
  HandEmulator(const Config& cfg, const TrialSpec& scene, const EmulatorOptions& opt, Clock* clock = nullptr);
  ~HandEmulator();
  HandEmulator(const HandEmulator&) = delete;
  HandEmulator& operator=(const HandEmulator&) = delete;

  int control_port() const;
  int camera_port() const;

  /// Runs until `stop` is set, duration_s has passed or the die fault fires (with
  /// die_exits_process false). Call once. Throws Error when the plant became unstable
  /// (after logging it and stopping the camera thread).
  void run(const std::atomic<bool>& stop);

  /// A copy of the counters (safe from any thread, while running too).
  EmulatorStats stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The stats as one JSON object (the "stats" event's fields), no newline.
std::string emulator_stats_json(const EmulatorStats& s);

}  // namespace vgrasp
