// Conversions between numpy arrays and the core's types, shared by every bind file.
// Images: uint8 H x W (grey) or H x W x 3/4 (RGB/RGBA). Point lists: float64 N x 2.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstring>
#include <opencv2/core.hpp>
#include <string>

#include "core/errors.h"
#include "core/geometry.h"

namespace vgrasp::py_conv {

namespace py = pybind11;

/// A cv::Mat of a uint8 image array: a view of a C-contiguous array (no copy; the caller
/// keeps the array alive), or its own copy when the array had to be made contiguous.
/// (Planning entry points check the image size through to_grey.)
inline cv::Mat image_view(const py::array& arr_in) {
  if (!py::isinstance<py::array_t<std::uint8_t>>(arr_in))
    throw InputError("image: expected a uint8 array, got dtype " + std::string(py::str(arr_in.dtype())));
  py::array_t<std::uint8_t, py::array::c_style> arr =
      py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>::ensure(arr_in);
  // `arr` is arr_in itself when it was already C-contiguous uint8, else a temporary copy
  // that dies with this function: then the Mat must own its pixels.
  const bool temporary = arr.ptr() != arr_in.ptr();
  auto wrap = [&](int type) {
    if (arr.shape(0) == 0 || arr.shape(1) == 0) throw InputError("image: the array is empty");
    if (arr.shape(0) > 1000000 || arr.shape(1) > 1000000) throw InputError("image: the array is too large");
    const cv::Mat view(static_cast<int>(arr.shape(0)), static_cast<int>(arr.shape(1)), type,
                       const_cast<std::uint8_t*>(arr.data()));
    return temporary ? view.clone() : view;
  };
  if (arr.ndim() == 2) return wrap(CV_8UC1);
  if (arr.ndim() == 3 && (arr.shape(2) == 3 || arr.shape(2) == 4 || arr.shape(2) == 1))
    return wrap(CV_8UC(static_cast<int>(arr.shape(2))));
  std::string shape;
  for (py::ssize_t i = 0; i < arr.ndim(); ++i) shape += (i ? " x " : "") + std::to_string(arr.shape(i));
  throw InputError("image: expected an H x W or H x W x 3 array, got shape " + (shape.empty() ? "()" : shape));
}

/// Copies a cv::Mat (8-bit, 1/3/4 channels) into a new numpy array.
inline py::array image_to_numpy(const cv::Mat& m) {
  const cv::Mat c = m.isContinuous() ? m : m.clone();
  std::vector<py::ssize_t> shape{c.rows, c.cols};
  if (c.channels() > 1) shape.push_back(c.channels());
  py::array_t<std::uint8_t> out(shape);
  std::memcpy(out.mutable_data(), c.data, c.total() * c.elemSize());
  return out;
}

inline py::array_t<double> points_to_numpy(const std::vector<Vec2>& pts) {
  py::array_t<double> out({static_cast<py::ssize_t>(pts.size()), static_cast<py::ssize_t>(2)});
  auto v = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < pts.size(); ++i) {
    v(static_cast<py::ssize_t>(i), 0) = pts[i].x();
    v(static_cast<py::ssize_t>(i), 1) = pts[i].y();
  }
  return out;
}

template <std::size_t N>
py::array_t<double> points_to_numpy(const std::array<Vec2, N>& pts) {
  return points_to_numpy(std::vector<Vec2>(pts.begin(), pts.end()));
}

/// Any N x 2 array-like of numbers -> points. Throws InputError naming `what`.
inline Polygon numpy_to_points(const py::object& obj, const std::string& what) {
  py::array_t<double, py::array::c_style | py::array::forcecast> arr;
  try {
    arr = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(obj);
  } catch (const py::error_already_set&) {
    throw InputError(what + ": expected an N x 2 array of numbers");
  }
  if (!arr || arr.ndim() != 2 || arr.shape(1) != 2) {
    std::string shape;
    if (arr)
      for (py::ssize_t i = 0; i < arr.ndim(); ++i) shape += (i ? " x " : "") + std::to_string(arr.shape(i));
    throw InputError(what + ": expected an N x 2 array of numbers" + (shape.empty() ? "" : ", got shape " + shape));
  }
  Polygon p(static_cast<std::size_t>(arr.shape(0)));
  auto v = arr.unchecked<2>();
  for (py::ssize_t i = 0; i < arr.shape(0); ++i) p[static_cast<std::size_t>(i)] = Vec2(v(i, 0), v(i, 1));
  return p;
}

inline Vec2 to_vec2(const py::object& obj, const std::string& what) {
  if (!py::isinstance<py::sequence>(obj) || py::isinstance<py::str>(obj))
    throw InputError(what + ": expected a pair (x, y)");
  const py::sequence seq = obj.cast<py::sequence>();
  if (py::len(seq) != 2)
    throw InputError(what + ": expected a pair (x, y), got " + std::to_string(py::len(seq)) + " values");
  try {
    return Vec2(seq[0].cast<double>(), seq[1].cast<double>());
  } catch (const py::cast_error&) {
    throw InputError(what + ": expected two numbers");
  }
}

inline py::tuple vec2_to_tuple(const Vec2& v) { return py::make_tuple(v.x(), v.y()); }

}  // namespace vgrasp::py_conv
