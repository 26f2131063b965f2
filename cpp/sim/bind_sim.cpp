// The paper's objects and the camera-like renderer.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings/numpy_conv.h"
#include "sim/objects.h"

namespace py = pybind11;

namespace vgrasp::bind {

using namespace vgrasp::py_conv;

void bind_sim(py::module_& m) {
  m.def("object_names", &object_names, "The paper's nine objects.");
  py::class_<ObjectSpec>(m, "ObjectSpec", "An object: outline in mm (centred on its area centroid) and physical data.")
      .def_readonly("name", &ObjectSpec::name)
      .def_property_readonly("outline_mm", [](const ObjectSpec& o) { return points_to_numpy(o.outline_mm); })
      .def_readonly("height_mm", &ObjectSpec::height_mm)
      .def_readonly("mass_g", &ObjectSpec::mass_g)
      .def_readonly("friction", &ObjectSpec::friction);
  m.def("object_spec", &object_spec, py::arg("name"), "One of object_names(); raises InputError otherwise.");

  py::class_<RenderParams>(m, "RenderParams", "Camera-like rendering of an object's footprint.")
      .def(py::init<>())
      .def_readwrite("width", &RenderParams::width)
      .def_readwrite("height", &RenderParams::height)
      .def_readwrite("px_per_mm", &RenderParams::px_per_mm)
      .def_readwrite("angle_rad", &RenderParams::angle_rad)
      .def_readwrite("centre_x", &RenderParams::centre_x)
      .def_readwrite("centre_y", &RenderParams::centre_y)
      .def_readwrite("dark_object", &RenderParams::dark_object)
      .def_readwrite("colour", &RenderParams::colour)
      .def_readwrite("object_level", &RenderParams::object_level)
      .def_readwrite("background_level", &RenderParams::background_level)
      .def_readwrite("vignette", &RenderParams::vignette)
      .def_readwrite("blur_sigma_px", &RenderParams::blur_sigma_px)
      .def_readwrite("noise_sigma", &RenderParams::noise_sigma)
      .def_readwrite("seed", &RenderParams::seed);

  m.def(
      "render_object",
      [](const py::object& outline_mm, const RenderParams& prm) {
        RenderedObject r = render_object(numpy_to_points(outline_mm, "outline_mm"), prm);
        return py::make_tuple(image_to_numpy(r.image), points_to_numpy(r.outline_px), vec2_to_tuple(r.centroid_px));
      },
      py::arg("outline_mm"), py::arg("params") = RenderParams(),
      "Renders an outline (mm): returns (image uint8 H x W x 3 RGB or H x W, true outline N x 2 px, true centroid).");
}

}  // namespace vgrasp::bind
