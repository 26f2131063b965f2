#include "control/leds.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <string>
#include <tuple>

#include "core/errors.h"

namespace vgrasp {

namespace {

void require_grey(const cv::Mat& grey, const char* who) {
  if (grey.empty()) throw InputError(std::string(who) + ": the image is empty");
  if (grey.type() != CV_8UC1) throw InputError(std::string(who) + ": expected an 8-bit single-channel (grey) image");
}

}  // namespace

std::vector<Vec2> detect_leds(const cv::Mat& grey, const LedParams& p) {
  require_grey(grey, "detect_leds");
  if (p.threshold < 1 || p.threshold > 255)
    throw InputError("detect_leds: threshold must be 1..255, got " + std::to_string(p.threshold));
  if (p.min_area_px < 1 || p.max_area_px < p.min_area_px)
    throw InputError("detect_leds: expected 1 <= min_area_px <= max_area_px, got " + std::to_string(p.min_area_px) +
                     " and " + std::to_string(p.max_area_px));
  // Pixels at or above the threshold, grouped 8-connected.
  cv::Mat bright, labels, stats, centroids;
  cv::threshold(grey, bright, p.threshold - 1, 255, cv::THRESH_BINARY);
  const int n = cv::connectedComponentsWithStats(bright, labels, stats, centroids, 8, CV_32S);
  std::vector<Vec2> out;
  for (int k = 1; k < n; ++k) {  // label 0 is the dark rest
    const int area = stats.at<int>(k, cv::CC_STAT_AREA);
    if (area < p.min_area_px || area > p.max_area_px) continue;
    const int x0 = stats.at<int>(k, cv::CC_STAT_LEFT), y0 = stats.at<int>(k, cv::CC_STAT_TOP);
    const int w = stats.at<int>(k, cv::CC_STAT_WIDTH), h = stats.at<int>(k, cv::CC_STAT_HEIGHT);
    // Grey-weighted centroid: weight I - threshold + 1, so the faint rim (where the
    // threshold cuts the blurred edge and pixelation makes the shape ragged) counts
    // little and the blob's symmetric core dominates.
    double sw = 0, sx = 0, sy = 0;
    for (int y = y0; y < y0 + h; ++y) {
      const int* lab = labels.ptr<int>(y);
      const uchar* g = grey.ptr<uchar>(y);
      for (int x = x0; x < x0 + w; ++x) {
        if (lab[x] != k) continue;
        const double wgt = g[x] - p.threshold + 1;
        sw += wgt, sx += wgt * x, sy += wgt * y;
      }
    }
    out.emplace_back(sx / sw, sy / sw);
  }
  std::sort(out.begin(), out.end(),
            [](const Vec2& a, const Vec2& b) { return a.y() < b.y() || (a.y() == b.y() && a.x() < b.x()); });
  return out;
}

LedTracker::LedTracker(const std::array<Vec2, 4>& initial, double gate_px) : last_(initial), gate_(gate_px) {
  if (!(std::isfinite(gate_px) && gate_px > 0))
    throw InputError("LedTracker: the gate must be a positive distance in px, got " + std::to_string(gate_px));
}

std::array<std::optional<Vec2>, 4> LedTracker::update(const std::vector<Vec2>& blobs,
                                                      const std::array<Vec2, 4>& predicted) {
  // Every (finger, blob) pair within the gate, nearest first; each pair is taken unless
  // its finger or its blob is already taken. This global greedy assignment never gives
  // one blob to two fingers, and a finger loses a contested blob only to a finger whose
  // prediction is nearer to it.
  std::vector<std::tuple<double, int, int>> pairs;
  for (int f = 0; f < 4; ++f)
    for (int b = 0; b < static_cast<int>(blobs.size()); ++b) {
      const double d = (blobs[static_cast<std::size_t>(b)] - predicted[static_cast<std::size_t>(f)]).norm();
      if (d <= gate_) pairs.emplace_back(d, f, b);
    }
  std::sort(pairs.begin(), pairs.end());
  std::array<std::optional<Vec2>, 4> out;
  std::vector<bool> blob_taken(blobs.size(), false);
  for (const auto& [d, f, b] : pairs) {
    if (out[static_cast<std::size_t>(f)] || blob_taken[static_cast<std::size_t>(b)]) continue;
    out[static_cast<std::size_t>(f)] = blobs[static_cast<std::size_t>(b)];
    blob_taken[static_cast<std::size_t>(b)] = true;
  }
  for (std::size_t f = 0; f < 4; ++f) {
    if (out[f]) {
      last_[f] = *out[f];
      lost_[f] = 0;
    } else {
      ++lost_[f];  // last_ keeps the last observed position
    }
  }
  return out;
}

std::optional<Vec2> find_object_seed(const cv::Mat& grey, int min_area_px, const std::vector<Vec2>& exclude,
                                     double exclude_radius_px) {
  require_grey(grey, "find_object_seed");
  // Smooth away the sensor noise so the threshold gives solid regions, then split dark
  // from light with Otsu's threshold (dark = foreground).
  cv::Mat smooth, dark, labels, stats, centroids;
  cv::GaussianBlur(grey, smooth, cv::Size(0, 0), 1.5, 1.5, cv::BORDER_REPLICATE);
  cv::threshold(smooth, dark, 0, 255, cv::THRESH_BINARY_INV | cv::THRESH_OTSU);
  const int n = cv::connectedComponentsWithStats(dark, labels, stats, centroids, 8, CV_32S);
  int best = -1, best_area = std::max(min_area_px, 1) - 1;
  for (int k = 1; k < n; ++k) {
    const int x0 = stats.at<int>(k, cv::CC_STAT_LEFT), y0 = stats.at<int>(k, cv::CC_STAT_TOP);
    const int w = stats.at<int>(k, cv::CC_STAT_WIDTH), h = stats.at<int>(k, cv::CC_STAT_HEIGHT);
    const int area = stats.at<int>(k, cv::CC_STAT_AREA);
    const bool touches_border = x0 == 0 || y0 == 0 || x0 + w == grey.cols || y0 + h == grey.rows;
    if (touches_border || area <= best_area) continue;
    // Regions at a known non-object (a fingertip's LED) are not the object.
    bool excluded = false;
    for (const Vec2& e : exclude) {
      const int ex = static_cast<int>(std::lround(e.x())), ey = static_cast<int>(std::lround(e.y()));
      const int r = static_cast<int>(std::ceil(std::max(0.0, exclude_radius_px)));
      for (int yy = std::max(0, ey - r); yy <= std::min(grey.rows - 1, ey + r) && !excluded; ++yy)
        for (int xx = std::max(0, ex - r); xx <= std::min(grey.cols - 1, ex + r) && !excluded; ++xx)
          excluded = (xx - ex) * (xx - ex) + (yy - ey) * (yy - ey) <= r * r && labels.at<int>(yy, xx) == k;
    }
    if (excluded) continue;
    best = k;
    best_area = area;
  }
  if (best < 0) return std::nullopt;
  // A blank frame still splits into two classes (vignette, noise): require the region to
  // be clearly darker than a ring of the surroundings 3-4 px outside it (beyond the blur).
  const int pad = 5;
  const cv::Rect box =
      cv::Rect(stats.at<int>(best, cv::CC_STAT_LEFT) - pad, stats.at<int>(best, cv::CC_STAT_TOP) - pad,
               stats.at<int>(best, cv::CC_STAT_WIDTH) + 2 * pad, stats.at<int>(best, cv::CC_STAT_HEIGHT) + 2 * pad) &
      cv::Rect(0, 0, grey.cols, grey.rows);
  // The region misses the border, so the box keeps at least one background pixel around it.
  const cv::Mat inside = labels(box) == best;
  cv::Mat near, far;
  cv::dilate(inside, near, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(5, 5)));
  cv::dilate(inside, far, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(9, 9)));
  const cv::Mat ring = far & ~near;
  constexpr double kMinContrast = 20.0;  // grey levels
  if (cv::countNonZero(ring) > 0 && cv::mean(smooth(box), ring)[0] - cv::mean(smooth(box), inside)[0] < kMinContrast)
    return std::nullopt;
  // The point deepest inside the region: the maximum of its distance transform.
  cv::Mat dist;
  cv::distanceTransform(inside, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  cv::Point at;
  cv::minMaxLoc(dist, nullptr, nullptr, nullptr, &at);
  return Vec2(box.x + at.x, box.y + at.y);
}

}  // namespace vgrasp
