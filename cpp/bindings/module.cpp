// The Python extension vgrasp._core. One bind file per C++ area, called in dependency
// order; python/vgrasp/__init__.py re-exports what users need.
#include <pybind11/pybind11.h>

#include <opencv2/core/utils/logger.hpp>

namespace py = pybind11;

namespace vgrasp::bind {
void bind_core(py::module_& m);
void bind_vision(py::module_& m);
void bind_hand(py::module_& m);
void bind_grasp(py::module_& m);
void bind_sim(py::module_& m);
void bind_control(py::module_& m);
void bind_driver(py::module_& m);
}  // namespace vgrasp::bind

PYBIND11_MODULE(_core, m) {
  m.doc() = "vgrasp core: vision, grasp quality, genetic algorithm, trajectories, execution, simulation (C++)";
  // Errors reach Python as typed exceptions; OpenCV's own log lines would only repeat them.
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
  m.attr("__version__") = VGRASP_VERSION;
  vgrasp::bind::bind_core(m);
  vgrasp::bind::bind_vision(m);
  vgrasp::bind::bind_hand(m);
  vgrasp::bind::bind_grasp(m);
  vgrasp::bind::bind_sim(m);
  vgrasp::bind::bind_control(m);
  vgrasp::bind::bind_driver(m);
}
