// Shared helpers of the C++ test suites (header only: the CMake glob compiles every
// tests/cpp/**/*.cpp into one binary, so helpers live here as inline functions).
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "core/geometry.h"
#include "core/simd.h"
#include "hand/kinematics.h"
#include "sim/camera.h"
#include "sim/objects.h"
#include "vision/contour.h"
#include "vision/image_io.h"
#include "vision/segmentation.h"

namespace vgrasp::test {

constexpr double kPi = 3.14159265358979323846;

/// Expects `stmt` to throw `type` whose what() contains `substr`.
#define VG_EXPECT_THROW_MSG(stmt, type, substr)                                       \
  do {                                                                                \
    bool vg_thrown_ = false;                                                          \
    try {                                                                             \
      stmt;                                                                           \
    } catch (const type& vg_e_) {                                                     \
      vg_thrown_ = true;                                                              \
      const std::string vg_msg_ = vg_e_.what();                                       \
      EXPECT_NE(vg_msg_.find(substr), std::string::npos)                              \
          << "message \"" << vg_msg_ << "\" does not contain \"" << (substr) << "\""; \
    } catch (const std::exception& vg_e_) {                                           \
      ADD_FAILURE() << "expected " #type ", got another exception: " << vg_e_.what(); \
      vg_thrown_ = true;                                                              \
    }                                                                                 \
    if (!vg_thrown_) ADD_FAILURE() << "expected " #type " from: " #stmt;              \
  } while (0)

/// A regular n-gon of circumradius r about c, counter-clockwise as displayed (y down).
inline Polygon circle_polygon(const Vec2& c, double r, int n, double phase = 0.0) {
  Polygon p;
  p.reserve(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    const double a = phase - 2.0 * kPi * k / n;
    p.emplace_back(c.x() + r * std::cos(a), c.y() + r * std::sin(a));
  }
  return p;
}

/// Axis-aligned square of half side h about c, counter-clockwise as displayed.
inline Polygon square_polygon(const Vec2& c, double h) {
  return {c + Vec2(-h, -h), c + Vec2(-h, h), c + Vec2(h, h), c + Vec2(h, -h)};
}

inline double angle_deg(const Vec2& a, const Vec2& b) {
  const double c = std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0);
  return std::acos(c) * 180.0 / kPi;
}

inline double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct DistanceStats {
  double mean = 0, max = 0;
};

/// Distances from each point to the closed polyline `truth`.
inline DistanceStats distance_stats(const std::vector<Vec2>& points, const Polygon& truth) {
  DistanceStats s;
  for (const Vec2& p : points) {
    const double d = distance_to_polyline(truth, p);
    s.mean += d;
    s.max = std::max(s.max, d);
  }
  if (!points.empty()) s.mean /= static_cast<double>(points.size());
  return s;
}

/// The outward unit normal of the true polygon's edge nearest to p, and p's distance to
/// the nearest vertex (corner).
inline void nearest_edge(const Polygon& poly, const Vec2& p, Vec2& normal, double& corner_dist) {
  double best = std::numeric_limits<double>::infinity();
  corner_dist = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2 a = poly[i], b = poly[(i + 1) % poly.size()];
    corner_dist = std::min(corner_dist, (p - a).norm());
    const double d = distance_to_polyline({a, b}, p);
    if (d < best) {
      best = d;
      const Vec2 e = (b - a).normalized();
      normal = Vec2(-e.y(), e.x());
      if (point_in_polygon(poly, 0.5 * (a + b) + 0.5 * normal)) normal = -normal;
    }
  }
}

/// One rendered object, segmented and contoured with the default vision configuration.
struct Analysed {
  RenderedObject ro;
  cv::Mat grey;
  Segmentation seg;
  Contour contour;
};

inline Analysed render_and_analyse(const Polygon& outline_mm, const RenderParams& prm = {},
                                   const VisionConfig& cfg = {}) {
  Analysed a;
  a.ro = render_object(outline_mm, prm);
  a.grey = to_grey(a.ro.image);
  Segmenter segmenter(cfg);
  a.seg = segmenter.segment(a.grey, a.ro.centroid_px);
  ContourExtractor extractor(cfg);
  a.contour = extractor.extract(a.grey, a.seg);
  return a;
}

/// A fresh temporary directory, removed with everything in it on destruction.
class TempDir {
 public:
  TempDir() {
    static int counter = 0;
    path_ = std::filesystem::temp_directory_path() /
            ("vgrasp_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

inline void write_text(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f << text;
}

/// The fingertips' start positions (tip sphere centres, world mm) of the default hand.
inline std::array<Eigen::Vector3d, 4> start_tips() {
  const HandGeometry g = default_hand_geometry();
  std::array<Eigen::Vector3d, 4> tips;
  for (std::size_t i = 0; i < 4; ++i)
    tips[i] = Eigen::Vector3d(g.fingers[i].start_mm.x(), g.fingers[i].start_mm.y(), g.tip_plane_height_mm);
  return tips;
}

/// A camera scene: a paper object's footprint at the origin (none for "") and the fingertips.
inline CameraScene camera_scene(const std::string& object, const std::array<Eigen::Vector3d, 4>& tips) {
  CameraScene s;
  if (!object.empty())
    for (const Vec2& p : object_spec(object).outline_mm) s.object_bottom.emplace_back(p.x(), p.y(), 0.0);
  s.fingertips = tips;
  return s;
}

// Runs body once per SIMD path this processor has (the cap set for each, restored after).
template <class Body>
inline void for_each_simd_path(Body body) {
  const SimdPath before = limit_simd_path(SimdPath::Avx512);
  const SimdPath widest = simd_path();
  for (const SimdPath p : {SimdPath::Scalar, SimdPath::Avx2, SimdPath::Avx512}) {
    if (static_cast<int>(p) > static_cast<int>(widest)) break;
    limit_simd_path(p);
    ASSERT_EQ(simd_path(), p);
    SCOPED_TRACE(simd_path_name(p));
    body(p);
  }
  limit_simd_path(before);
}

}  // namespace vgrasp::test
