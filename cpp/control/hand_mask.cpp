#include "control/hand_mask.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <string>

#include "core/errors.h"

namespace vgrasp {

std::array<Vec2, 4> finger_chain_mm(const FingerGeometry& g, const JointVec& q, std::array<double, 4>* height_mm) {
  // The same walk as FingerKinematics::forward: flexion angles accumulate along the
  // chain, the whole chain turned to the heading plus the abduction.
  std::array<Vec2, 4> out{};
  const double dir = g.heading_rad + q[0];
  const Vec2 u(std::cos(dir), std::sin(dir));
  double a = 0, r = 0;
  std::array<double, 4> z{};  // below the base
  out[0] = g.base_mm;
  for (std::size_t k = 0; k < 3; ++k) {
    a += q[k + 1];
    r += g.link_mm[k] * std::cos(a);
    z[k + 1] = z[k] - g.link_mm[k] * std::sin(a);
    out[k + 1] = g.base_mm + r * u;
  }
  if (height_mm)
    for (std::size_t k = 0; k < 4; ++k) (*height_mm)[k] = z[k] - z[3];
  return out;
}

std::array<Vec2, 4> finger_chain_px(const std::array<Vec2, 4>& chain_mm, const Vec2& led_px, const Eigen::Matrix2d& J) {
  std::array<Vec2, 4> out{};
  for (std::size_t k = 0; k < 4; ++k) out[k] = led_px + J * (chain_mm[k] - chain_mm[3]);
  return out;
}

void erase_fingers(cv::Mat& grey, const std::array<std::array<Vec2, 4>, 4>& chains_px,
                   const std::array<std::array<double, 4>, 4>& radius_px, int level, int keep_at_most) {
  if (grey.empty() || grey.type() != CV_8UC1) throw InputError("erase_fingers: expected a non-empty 8-bit grey image");
  if (level < 0 || level > 255) throw InputError("erase_fingers: level must be 0..255, got " + std::to_string(level));
  if (keep_at_most >= 0) {  // paint a mask, then only the brighter pixels under it
    cv::Mat mask(grey.size(), CV_8UC1, cv::Scalar(0));
    erase_fingers(mask, chains_px, radius_px, 255);
    const auto keep = static_cast<uchar>(std::min(keep_at_most, 255));
    for (int y = 0; y < grey.rows; ++y) {
      uchar* g = grey.ptr<uchar>(y);
      const uchar* m = mask.ptr<uchar>(y);
      for (int x = 0; x < grey.cols; ++x)
        if (m[x] && g[x] > keep) g[x] = static_cast<uchar>(level);
    }
    return;
  }
  constexpr int kShift = 4;  // sub-pixel coordinates for cv::line / cv::circle
  constexpr double kScale = 1 << kShift;
  // Far-off points (a finger out of view) are clipped by OpenCV; keep them in int range.
  const auto pt = [&](const Vec2& p) {
    return cv::Point(static_cast<int>(std::lround(std::clamp(p.x(), -1e5, 1e5) * kScale)),
                     static_cast<int>(std::lround(std::clamp(p.y(), -1e5, 1e5) * kScale)));
  };
  for (const auto& radii : radius_px)
    for (const double r : radii)
      if (!(std::isfinite(r) && r >= 0 && r < 1e4)) throw InputError("erase_fingers: expected a non-negative radius");
  for (std::size_t f = 0; f < 4; ++f) {
    const auto& c = chains_px[f];
    const auto& radii = radius_px[f];
    for (std::size_t k = 0; k + 1 < 4; ++k) {
      if (!c[k].allFinite() || !c[k + 1].allFinite()) continue;
      const int thick = std::max(1, static_cast<int>(std::lround(2 * std::max(radii[k], radii[k + 1]))));
      cv::line(grey, pt(c[k]), pt(c[k + 1]), cv::Scalar(level), thick, cv::LINE_8, kShift);
    }
    if (c[3].allFinite())
      cv::circle(grey, pt(c[3]), static_cast<int>(std::lround(radii[3] * kScale)), cv::Scalar(level), cv::FILLED,
                 cv::LINE_8, kShift);
  }
}

}  // namespace vgrasp
