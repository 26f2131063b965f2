// The embedded controller from Python: run_controller with the GIL released (the
// real-time thread and the vision/servo thread never touch Python), its result as the
// same JSON line vgrasp-controller prints.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>
#include <string>

#include "core/errors.h"
#include "driver/controller.h"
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
        py::gil_scoped_release release;
        return run_bare_loop(period_ms, seconds, fifo, priority);
      },
      py::arg("period_ms") = 1.0, py::arg("seconds") = 1.0, py::arg("fifo") = false, py::arg("priority") = 80,
      "A bare clock_nanosleep(TIMER_ABSTIME) loop on the calling thread (the machine's wake-up latency); "
      "its figures as JSON text.");
  m.def(
      "parse_udp_url",
      [](const std::string& url) {
        const UdpEndpoint e = parse_udp_url(url);
        return py::make_tuple(e.host, e.port);
      },
      py::arg("url"), "Splits \"udp://HOST:PORT\" into (host, port); InputError otherwise.");
}

}  // namespace vgrasp::bind
