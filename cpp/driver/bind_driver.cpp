// The embedded controller from Python: run_controller with the GIL released (the
// real-time thread and the vision/servo thread never touch Python), its result as a typed
// object whose to_json() is the JSON line vgrasp-controller prints, byte for byte; the
// same for the bare loop's result (BareLoopResult, the line of --bare-loop).
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>
#include <string>

#include "control/executor.h"
#include "core/errors.h"
#include "driver/controller.h"
#include "driver/link.h"
#include "driver/realtime.h"
#include "driver/rt_loop.h"
#include "driver/udp.h"

namespace py = pybind11;

namespace vgrasp::bind {

void bind_driver(py::module_& m) {
  py::class_<RealtimeGrant>(m, "RealtimeGrant", "What the real-time thread was granted.")
      .def_readonly("sched_fifo", &RealtimeGrant::sched_fifo)
      .def_readonly("mlockall", &RealtimeGrant::mlockall)
      .def_readonly("stack_prefaulted", &RealtimeGrant::stack_prefaulted)
      .def_readonly("priority", &RealtimeGrant::priority)
      .def_readonly("sched_error", &RealtimeGrant::sched_error)
      .def_readonly("mlock_error", &RealtimeGrant::mlock_error)
      .def("missing", &RealtimeGrant::missing, "What is missing, with the system's reasons (empty: nothing).");
  py::class_<wire::LinkCounters>(m, "LinkCounters",
                                 "Per-link datagram counters: every datagram received lands in exactly one verdict.")
      .def_readonly("received", &wire::LinkCounters::received)
      .def_readonly("accepted", &wire::LinkCounters::accepted)
      .def_readonly("corrupt", &wire::LinkCounters::corrupt)
      .def_readonly("bad_version", &wire::LinkCounters::bad_version)
      .def_readonly("wrong_type", &wire::LinkCounters::wrong_type)
      .def_readonly("duplicate", &wire::LinkCounters::duplicate)
      .def_readonly("reordered", &wire::LinkCounters::reordered)
      .def_readonly("late", &wire::LinkCounters::late)
      .def_readonly("unauthenticated", &wire::LinkCounters::unauthenticated)
      .def_readonly("seq_jump", &wire::LinkCounters::seq_jump)
      .def_readonly("off_clock", &wire::LinkCounters::off_clock)
      .def_readonly("clock_steps", &wire::LinkCounters::clock_steps);
  py::class_<TimingSummary>(m, "TimingSummary", "The real-time loop's cycle timing (microseconds).")
      .def_readonly("cycles", &TimingSummary::cycles)
      .def_readonly("deadline_misses", &TimingSummary::deadline_misses)
      .def_readonly("stalls", &TimingSummary::stalls)
      .def_readonly("worst_cycle", &TimingSummary::worst_cycle)
      .def_readonly("jitter_histogram", &TimingSummary::jitter_histogram)
      .def_readonly("late_p50_us", &TimingSummary::late_p50_us)
      .def_readonly("late_p99_us", &TimingSummary::late_p99_us)
      .def_readonly("late_p999_us", &TimingSummary::late_p999_us)
      .def_readonly("late_worst_us", &TimingSummary::late_worst_us)
      .def_readonly("jitter_p50_us", &TimingSummary::jitter_p50_us)
      .def_readonly("jitter_p99_us", &TimingSummary::jitter_p99_us)
      .def_readonly("jitter_p999_us", &TimingSummary::jitter_p999_us)
      .def_readonly("jitter_worst_us", &TimingSummary::jitter_worst_us)
      .def_readonly("compute_p50_us", &TimingSummary::compute_p50_us)
      .def_readonly("compute_p99_us", &TimingSummary::compute_p99_us);
  py::class_<ControllerResult>(m, "ControllerResult",
                               "The controller's result (docs/driver.md); to_json() is the line vgrasp-controller "
                               "prints last.")
      .def_readonly("exit_code", &ControllerResult::exit_code)
      .def_readonly("outcome", &ControllerResult::outcome)
      .def_readonly("reason", &ControllerResult::reason)
      .def_property_readonly("stop", [](const ControllerResult& r) { return std::string(stop_reason_name(r.stop)); })
      .def_readonly("stop_cycle", &ControllerResult::stop_cycle)
      .def_readonly("silence_at_stop_ms", &ControllerResult::silence_at_stop_ms)
      .def_readonly("since_last_valid_ms", &ControllerResult::since_last_valid_ms)
      .def_readonly("share_at_stop", &ControllerResult::share_at_stop)
      .def_readonly("signal_cycle", &ControllerResult::signal_cycle)
      .def_readonly("report", &ControllerResult::report, "The execution report (None when no grasp ran).")
      .def_readonly("realtime", &ControllerResult::realtime)
      .def_readonly("link", &ControllerResult::link)
      .def_readonly("timing", &ControllerResult::timing)
      .def_readonly("wall_s", &ControllerResult::wall_s)
      .def_readonly("events_dropped", &ControllerResult::events_dropped)
      .def_readonly("limited_cycles", &ControllerResult::limited_cycles)
      .def_readonly("stale_states", &ControllerResult::stale_states)
      .def("to_json", &result_json, "The result as the JSON line vgrasp-controller prints.");
  m.def(
      "run_controller",
      [](Config cfg, std::optional<std::string> driver, std::optional<std::string> log, double idle_s,
         bool handle_signals) {
        if (driver) cfg.driver.driver = *driver;
        if (log) cfg.driver.log = *log;
        cfg.validate();
        if (!(idle_s >= 0 && idle_s <= 86400)) throw InputError("idle_s: expected 0..86400 seconds");
        ControllerOptions opt;
        opt.idle_s = idle_s;
        opt.handle_signals = handle_signals;
        ControllerResult r;
        {
          py::gil_scoped_release release;
          r = run_controller(cfg, opt);
        }
        return r;
      },
      py::arg("config"), py::arg("driver") = py::none(), py::arg("log") = py::none(), py::arg("idle_s") = 0.0,
      py::arg("handle_signals") = true,
      "Runs the embedded controller (a grasp, or idle_s seconds of holding) against the driver "
      "(\"sim\" or \"udp://HOST:PORT\"; default: the configuration's). Returns a ControllerResult.");
  py::class_<BareLoopResult>(m, "BareLoopResult",
                             "A bare loop's result (docs/driver.md); to_json() is the line vgrasp-controller "
                             "--bare-loop prints.")
      .def_readonly("sched_fifo", &BareLoopResult::sched_fifo)
      .def_readonly("mlockall", &BareLoopResult::mlockall)
      .def_readonly("timing", &BareLoopResult::timing)
      .def("to_json", &BareLoopResult::to_json, "The result as the JSON line vgrasp-controller --bare-loop prints.")
      .def(
          "to_dict",
          [](const BareLoopResult& r) -> py::dict { return py::module_::import("json").attr("loads")(r.to_json()); },
          "The JSON line as a dict.");
  m.def(
      "bare_sleep_loop",
      [](double period_ms, double seconds, bool fifo, int priority) {
        py::gil_scoped_release release;
        return run_bare_loop(period_ms, seconds, fifo, priority);
      },
      py::arg("period_ms") = 1.0, py::arg("seconds") = 1.0, py::arg("fifo") = false, py::arg("priority") = 80,
      "A bare clock_nanosleep(TIMER_ABSTIME) loop on the calling thread (the machine's wake-up latency); "
      "returns a BareLoopResult.");
  m.def(
      "parse_udp_url",
      [](const std::string& url) {
        const UdpEndpoint e = parse_udp_url(url);
        return py::make_tuple(e.host, e.port);
      },
      py::arg("url"), "Splits \"udp://HOST:PORT\" into (host, port); InputError otherwise.");
}

}  // namespace vgrasp::bind
