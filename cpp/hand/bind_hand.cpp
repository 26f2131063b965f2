// Hand model for planning (image pixels).
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings/numpy_conv.h"
#include "hand/hand_model.h"

namespace py = pybind11;

namespace vgrasp::bind {

using namespace vgrasp::py_conv;

void bind_hand(py::module_& m) {
  py::class_<Finger>(m, "Finger",
                     "One finger: start, range (centre and polygon) and fingertip radius, in image pixels.")
      .def_readonly("name", &Finger::name)
      .def_property_readonly("start", [](const Finger& f) { return vec2_to_tuple(f.start); })
      .def_property_readonly("range_centre", [](const Finger& f) { return vec2_to_tuple(f.range.centre()); })
      .def_property_readonly("range_polygon", [](const Finger& f) { return points_to_numpy(f.range.polygon()); })
      .def_readonly("tip_radius", &Finger::tip_radius)
      .def(
          "range_ratio", [](const Finger& f, const py::object& p) { return f.range.ratio(to_vec2(p, "point")); },
          py::arg("point"), "rho = |p - d| / r(theta): 0 at the range centre, 1 on its boundary.")
      .def(
          "range_extent",
          [](const Finger& f, double dx, double dy) {
            if (dx == 0 && dy == 0) throw InputError("range_extent: the direction must be non-zero");
            return f.range.extent(dx, dy);
          },
          py::arg("dx"), py::arg("dy"),
          "r(theta): distance from the range centre to its boundary in direction (dx, dy).");

  py::class_<Hand>(m, "Hand", "The four fingers (thumb, index, middle, ring) and the force limit.")
      .def_static(
          "for_frame",
          [](double x0, double y0, double w, double h, const HandConfig& cfg) {
            return Hand::for_frame(x0, y0, w, h, cfg);
          },
          py::arg("x0"), py::arg("y0"), py::arg("width"), py::arg("height"), py::arg("config") = HandConfig(),
          "The default hand laid out in a frame (image pixels), with the configuration's overrides.")
      .def_static(
          "for_image", [](int w, int h, const HandConfig& cfg) { return Hand::for_frame(0, 0, w, h, cfg); },
          py::arg("width"), py::arg("height"), py::arg("config") = HandConfig(),
          "The default hand for a width x height image.")
      .def_property_readonly("fingers",
                             [](const Hand& h) { return std::vector<Finger>(h.fingers.begin(), h.fingers.end()); })
      .def_readonly("force_limit", &Hand::force_limit);
}

}  // namespace vgrasp::bind
