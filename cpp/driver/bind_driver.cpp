// The embedded controller from Python: run_controller with the GIL released (the
// real-time thread and the vision/servo thread never touch Python), its result as the
// same JSON line vgrasp-controller prints.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <pthread.h>
#include <sched.h>

#include <optional>
#include <string>

#include "core/errors.h"
#include "driver/controller.h"
#include "driver/realtime.h"
#include "driver/udp.h"

namespace py = pybind11;

namespace vgrasp::bind {

void bind_driver(py::module_& m) {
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
        return result_json(r);
      },
      py::arg("config"), py::arg("driver") = py::none(), py::arg("log") = py::none(), py::arg("idle_s") = 0.0,
      py::arg("handle_signals") = true,
      "Runs the embedded controller (a grasp, or idle_s seconds of holding) against the driver "
      "(\"sim\" or \"udp://HOST:PORT\"; default: the configuration's). Returns the result as JSON text.");
  m.def(
      "bare_sleep_loop",
      [](double period_ms, double seconds, bool fifo, int priority) {
        if (!(period_ms >= 0.1 && period_ms <= 100)) throw InputError("period_ms: expected 0.1..100");
        if (!(seconds > 0 && seconds <= 3600)) throw InputError("seconds: expected 0 < seconds <= 3600");
        py::gil_scoped_release release;
        std::string err;
        int old_policy = SCHED_OTHER;
        sched_param old_param{};
        pthread_getschedparam(pthread_self(), &old_policy, &old_param);
        const bool got = fifo && set_fifo(priority, err);
        const auto period_ns = static_cast<std::int64_t>(period_ms * 1e6);
        const TimingSummary t =
            summarize(bare_sleep_loop(period_ns, static_cast<std::uint64_t>(seconds * 1e3 / period_ms), 2'000'000));
        if (got) pthread_setschedparam(pthread_self(), old_policy, &old_param);  // the caller's thread as it was
        py::gil_scoped_acquire acquire;
        py::dict d;
        d["sched_fifo"] = got;
        d["cycles"] = t.cycles;
        d["deadline_misses"] = t.deadline_misses;
        d["stalls"] = t.stalls;
        d["late_p50_us"] = t.late_p50_us;
        d["late_p99_us"] = t.late_p99_us;
        d["late_p999_us"] = t.late_p999_us;
        d["late_worst_us"] = t.late_worst_us;
        d["jitter_p50_us"] = t.jitter_p50_us;
        d["jitter_p99_us"] = t.jitter_p99_us;
        d["jitter_p999_us"] = t.jitter_p999_us;
        d["jitter_worst_us"] = t.jitter_worst_us;
        return d;
      },
      py::arg("period_ms") = 1.0, py::arg("seconds") = 1.0, py::arg("fifo") = false, py::arg("priority") = 80,
      "A bare clock_nanosleep(TIMER_ABSTIME) loop on the calling thread: the machine's wake-up latency.");
  m.def("parse_udp_url", [](const std::string& url) {
    const UdpEndpoint e = parse_udp_url(url);
    return py::make_tuple(e.host, e.port);
  }, py::arg("url"), "Splits \"udp://HOST:PORT\" into (host, port); InputError otherwise.");
}

}  // namespace vgrasp::bind
