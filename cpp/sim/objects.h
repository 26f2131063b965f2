// The paper's nine test objects (figures 4-12) as outlines in millimetres, and a camera-
// like renderer of an object's footprint as seen from below the transparent table.
// Outline frame: millimetres, centred on the area centroid, x right, y down as imaged.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/geometry.h"

namespace vgrasp {

struct ObjectSpec {
  std::string name;
  Polygon outline_mm;  ///< counter-clockwise as displayed, area centroid at the origin
  double height_mm;    ///< prism height (for the simulation)
  double mass_g;
  double friction;  ///< Coulomb coefficient against the fingertips
};

/// "cross", "circle", "hexagon", "pentagon", "pie_slice", "square", "star", "trapezoid", "triangle".
const std::vector<std::string>& object_names();
/// Throws InputError for an unknown name (the message lists the known ones).
ObjectSpec object_spec(const std::string& name);

struct RenderParams {
  int width = 640, height = 480;
  double px_per_mm = 4.0;
  double angle_rad = 0.0;               ///< rotation of the object in the image
  double centre_x = -1, centre_y = -1;  ///< where the centroid lands (px); < 0: image centre
  bool dark_object = true;              ///< dark footprint on a lit table, or the reverse
  bool colour = true;                   ///< RGB output (H x W x 3), else grey
  double object_level = 55;             ///< mean grey of the object
  double background_level = 200;        ///< mean grey of the table at the image centre
  double vignette = 0.18;               ///< relative fall-off of the light toward the corners
  double blur_sigma_px = 0.8;           ///< optical blur
  double noise_sigma = 3.0;             ///< sensor noise, grey levels
  std::uint64_t seed = 1;               ///< noise seed
};

struct RenderedObject {
  cv::Mat image;       ///< CV_8UC3 (RGB) or CV_8UC1
  Polygon outline_px;  ///< the true outline in image pixels
  Vec2 centroid_px;    ///< the true area centroid in image pixels
};

/// Renders an outline: exact area coverage (16x16 supersampling), lighting, blur, noise.
RenderedObject render_object(const Polygon& outline_mm, const RenderParams& params = {});

/// A regular polygon or circle helper (n vertices, circumradius r), counter-clockwise as displayed.
Polygon regular_polygon(int n, double r, double phase_rad = 0.0);

}  // namespace vgrasp
