#include "sim/objects.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/errors.h"

namespace vgrasp {

namespace {

// Counter-clockwise as displayed (y down) means decreasing angle in the usual sense.
Polygon ccw(Polygon p) {
  if (signed_area(p) > 0) std::reverse(p.begin(), p.end());
  return p;
}

Polygon centred(Polygon p) {
  const Vec2 c = area_centroid(p);
  for (Vec2& q : p) q -= c;
  return ccw(p);
}

}  // namespace

Polygon regular_polygon(int n, double r, double phase_rad) {
  Polygon p;
  for (int k = 0; k < n; ++k) {
    const double a = phase_rad - 2.0 * M_PI * k / n;
    p.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  return ccw(p);
}

const std::vector<std::string>& object_names() {
  static const std::vector<std::string> names = {"cross",  "circle", "hexagon",   "pentagon", "pie_slice",
                                                 "square", "star",   "trapezoid", "triangle"};
  return names;
}

ObjectSpec object_spec(const std::string& name) {
  // Sizes chosen to fit a Utah/MIT hand's fingertip workspace; heights, masses and
  // friction are the documented defaults of docs/objects.md.
  const double up = -M_PI / 2;  // pointing up in the image
  ObjectSpec o;
  o.name = name;
  o.height_mm = 25;
  o.friction = 0.8;
  if (name == "cross") {
    const double a = 25, b = 8;  // half length, half width of the arms
    o.outline_mm = {{-b, -a}, {b, -a}, {b, -b}, {a, -b}, {a, b},   {b, b},
                    {b, a},   {-b, a}, {-b, b}, {-a, b}, {-a, -b}, {-b, -b}};
    o.mass_g = 40;
  } else if (name == "circle") {
    o.outline_mm = regular_polygon(360, 24.0);
    o.mass_g = 50;
  } else if (name == "hexagon") {
    o.outline_mm = regular_polygon(6, 25.0, 0.0);
    o.mass_g = 45;
  } else if (name == "pentagon") {
    o.outline_mm = regular_polygon(5, 26.0, up);
    o.mass_g = 42;
  } else if (name == "pie_slice") {
    // A 60-degree slice of radius 50 mm, apex down.
    Polygon p{{0, 0}};
    for (int k = 0; k <= 40; ++k) {
      const double a = up + M_PI / 6 - (M_PI / 3) * k / 40.0;
      p.emplace_back(50 * std::cos(a), 50 * std::sin(a));
    }
    o.outline_mm = p;
    o.mass_g = 40;
  } else if (name == "square") {
    o.outline_mm = {{-21, -21}, {21, -21}, {21, 21}, {-21, 21}};
    o.mass_g = 50;
  } else if (name == "star") {
    Polygon p;
    for (int k = 0; k < 10; ++k) {
      const double a = up + M_PI * k / 5;
      const double r = k % 2 == 0 ? 28.0 : 13.0;
      p.emplace_back(r * std::cos(a), r * std::sin(a));
    }
    o.outline_mm = p;
    o.mass_g = 30;
  } else if (name == "trapezoid") {
    o.outline_mm = {{-15, -17}, {15, -17}, {28, 17}, {-28, 17}};
    o.mass_g = 45;
  } else if (name == "triangle") {
    o.outline_mm = regular_polygon(3, 50.0 / std::sqrt(3.0), up);
    o.mass_g = 35;
  } else {
    std::string known;
    for (const auto& n : object_names()) known += (known.empty() ? "" : ", ") + n;
    throw InputError("unknown object '" + name + "' (known: " + known + ")");
  }
  o.outline_mm = centred(o.outline_mm);
  return o;
}

RenderedObject render_object(const Polygon& outline_mm, const RenderParams& prm) {
  if (prm.width < 8 || prm.height < 8) throw InputError("render: the image must be at least 8x8 px");
  if (!(prm.px_per_mm > 0)) throw InputError("render: px_per_mm must be positive");
  if (outline_mm.size() < 3) throw InputError("render: the outline needs at least 3 points");
  RenderedObject out;
  const double cx = prm.centre_x >= 0 ? prm.centre_x : 0.5 * (prm.width - 1);
  const double cy = prm.centre_y >= 0 ? prm.centre_y : 0.5 * (prm.height - 1);
  const double ca = std::cos(prm.angle_rad), sa = std::sin(prm.angle_rad);
  const Vec2 c_mm = area_centroid(outline_mm);
  for (const Vec2& p : outline_mm) {
    const Vec2 q = p - c_mm;
    out.outline_px.emplace_back(cx + prm.px_per_mm * (ca * q.x() - sa * q.y()),
                                cy + prm.px_per_mm * (sa * q.x() + ca * q.y()));
  }
  out.centroid_px = Vec2(cx, cy);

  // Coverage: fill at 16x supersampling over the outline's box, average 16x16 blocks.
  // Pixel centres are integers; supersample k of pixel i covers [i-1/2 + k/S, i-1/2 + (k+1)/S).
  const int S = 16;
  const Box bb = bounding_box(out.outline_px);
  const double x0 = bb.x0, y0 = bb.y0, x1 = bb.x1, y1 = bb.y1;
  const cv::Rect img(0, 0, prm.width, prm.height);
  const cv::Rect box = cv::Rect(static_cast<int>(std::floor(x0)) - 2, static_cast<int>(std::floor(y0)) - 2,
                                static_cast<int>(std::ceil(x1 - x0)) + 5, static_cast<int>(std::ceil(y1 - y0)) + 5) &
                       img;
  cv::Mat coverage(prm.height, prm.width, CV_32F, cv::Scalar(0));
  if (box.area() > 0) {
    cv::Mat big(box.height * S, box.width * S, CV_8UC1, cv::Scalar(0));
    const int shift = 4;
    std::vector<cv::Point> pts;
    for (const Vec2& p : out.outline_px) {
      // big-pixel centre coordinate X = (x - box.x + 1/2) S - 1/2
      const double X = (p.x() - box.x + 0.5) * S - 0.5, Y = (p.y() - box.y + 0.5) * S - 0.5;
      pts.emplace_back(static_cast<int>(std::lround(X * (1 << shift))),
                       static_cast<int>(std::lround(Y * (1 << shift))));
    }
    cv::fillPoly(big, std::vector<std::vector<cv::Point>>{pts}, cv::Scalar(255), cv::LINE_8, shift);
    cv::Mat small;
    cv::resize(big, small, box.size(), 0, 0, cv::INTER_AREA);
    small.convertTo(coverage(box), CV_32F, 1.0 / 255.0);
  }

  // Lighting: the table is lit from one side with a vignette; the object's footprint
  // is shaded a little across its width.
  cv::Mat lum(prm.height, prm.width, CV_32F);
  const double rmax2 = 0.25 * (double(prm.width) * prm.width + double(prm.height) * prm.height);
  const double fg = prm.dark_object ? prm.object_level : prm.background_level;
  const double bg = prm.dark_object ? prm.background_level : prm.object_level;
  for (int y = 0; y < prm.height; ++y) {
    float* l = lum.ptr<float>(y);
    const float* a = coverage.ptr<float>(y);
    for (int x = 0; x < prm.width; ++x) {
      const double dx = x - 0.5 * prm.width, dy = y - 0.5 * prm.height;
      const double light = (1.0 - prm.vignette * (dx * dx + dy * dy) / rmax2) * (1.0 + 0.04 * dx / prm.width);
      const double b = bg * light;
      const double o = fg * (1.0 + 0.06 * dy / prm.height);
      l[x] = static_cast<float>(a[x] * o + (1.0 - a[x]) * b);
    }
  }
  if (prm.blur_sigma_px > 0)
    cv::GaussianBlur(lum, lum, cv::Size(0, 0), prm.blur_sigma_px, prm.blur_sigma_px, cv::BORDER_REPLICATE);
  cv::RNG rng(prm.seed);
  const double tint[3] = {0.97, 1.0, 1.04};  // a slightly bluish table (R, G, B)
  if (prm.colour) {
    out.image.create(prm.height, prm.width, CV_8UC3);
    for (int y = 0; y < prm.height; ++y) {
      const float* l = lum.ptr<float>(y);
      cv::Vec3b* px = out.image.ptr<cv::Vec3b>(y);
      for (int x = 0; x < prm.width; ++x)
        for (int ch = 0; ch < 3; ++ch)
          px[x][ch] = cv::saturate_cast<uchar>(l[x] * tint[ch] + rng.gaussian(prm.noise_sigma));
    }
  } else {
    out.image.create(prm.height, prm.width, CV_8UC1);
    for (int y = 0; y < prm.height; ++y) {
      const float* l = lum.ptr<float>(y);
      uchar* px = out.image.ptr<uchar>(y);
      for (int x = 0; x < prm.width; ++x) px[x] = cv::saturate_cast<uchar>(l[x] + rng.gaussian(prm.noise_sigma));
    }
  }
  return out;
}

}  // namespace vgrasp
