// Vision (§4): image files, segmentation, contour.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings/numpy_conv.h"
#include "vision/contour.h"
#include "vision/image_io.h"
#include "vision/segmentation.h"

namespace py = pybind11;

namespace vgrasp::bind {

using namespace vgrasp::py_conv;

void bind_vision(py::module_& m) {
  m.def(
      "read_image", [](const std::string& path) { return image_to_numpy(read_grey_image(path)); }, py::arg("path"),
      "Reads an image file as a uint8 grey H x W array; raises InputError for a missing, empty, truncated or "
      "non-image file.");
  m.def(
      "to_grey", [](const py::array& image) { return image_to_numpy(to_grey(image_view(image), true)); },
      py::arg("image"), "Converts a uint8 grey or RGB(A) array to grey (H x W).");
  m.def(
      "write_image",
      [](const std::string& path, const py::array& image) { write_image(path, image_view(image), true); },
      py::arg("path"), py::arg("image"),
      "Writes a uint8 grey or RGB array; the extension picks the codec. Atomic: no partial file on failure.");

  py::class_<Segmentation>(m, "Segmentation", "Result of the seeded flood fill and median filter (image pixels).")
      .def_property_readonly(
          "mask", [](const Segmentation& s) { return image_to_numpy(s.mask); }, "uint8 H x W mask, 255 on the object")
      .def_property_readonly(
          "bbox", [](const Segmentation& s) { return py::make_tuple(s.bbox.x, s.bbox.y, s.bbox.width, s.bbox.height); },
          "(x, y, width, height) of the region")
      .def_property_readonly(
          "centroid", [](const Segmentation& s) { return vec2_to_tuple(s.centroid); },
          "mean pixel coordinate of the region (x, y)")
      .def_readonly("area_px", &Segmentation::area_px)
      .def_readonly("seed_grey", &Segmentation::seed_grey);

  m.def(
      "segment",
      [](const py::array& image, const py::object& seed, const VisionConfig& cfg) {
        const cv::Mat grey = to_grey(image_view(image), true);
        const Vec2 s = to_vec2(seed, "seed");
        Segmenter seg(cfg);
        return Segmentation(seg.segment(grey, s));
      },
      py::arg("image"), py::arg("seed"), py::arg("config") = VisionConfig(),
      "Seeded flood-fill region growing plus median filter. `seed` is (x, y) inside the object. Raises InputError "
      "when the seed is outside the image or on the background, or the region is too small.");

  py::class_<Contour>(
      m, "Contour",
      "Closed sub-pixel contour parameterised by normalised arc length s in [0, 1) (image pixels): s = 0 "
      "at the smallest y (then x), counter-clockwise as displayed, outward unit normals.")
      .def_static(
          "from_outline",
          [](const py::object& points, const py::object& centroid, double spacing_px, double normal_width_px) {
            return Contour::from_outline(numpy_to_points(points, "outline"), to_vec2(centroid, "centroid"), spacing_px,
                                         normal_width_px);
          },
          py::arg("points"), py::arg("centroid"), py::arg("spacing_px") = 1.0, py::arg("normal_width_px") = 6.0,
          "Builds a contour from an N x 2 outline and the centre of mass.")
      .def_property_readonly(
          "points", [](const Contour& c) { return points_to_numpy(c.points()); }, "N x 2 samples")
      .def_property_readonly(
          "normals", [](const Contour& c) { return points_to_numpy(c.normals()); }, "N x 2 outward unit normals")
      .def_property_readonly("centroid", [](const Contour& c) { return vec2_to_tuple(c.centroid()); })
      .def_property_readonly("length", &Contour::length, "arc length in px")
      .def_property_readonly("max_radius", &Contour::max_radius, "largest distance from the centroid to a sample (L)")
      .def_property_readonly("min_radius", &Contour::min_radius, "smallest distance from the centroid to a sample (l)")
      .def(
          "point_at", [](const Contour& c, double s) { return vec2_to_tuple(c.point_at(s)); }, py::arg("s"), "alpha(s)")
      .def(
          "normal_at", [](const Contour& c, double s) { return vec2_to_tuple(c.normal_at(s)); }, py::arg("s"),
          "outward unit normal at s")
      .def("__len__", &Contour::size);

  m.def(
      "extract_contour",
      [](const py::array& image, const Segmentation& seg, const VisionConfig& cfg) {
        const cv::Mat grey = to_grey(image_view(image), true);
        ContourExtractor ex(cfg);
        return ex.extract(grey, seg);
      },
      py::arg("image"), py::arg("segmentation"), py::arg("config") = VisionConfig(),
      "Sub-pixel outer boundary from the grey levels along the mask's edge, resampled, with normals.");
}

}  // namespace vgrasp::bind
