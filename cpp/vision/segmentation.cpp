#include "vision/segmentation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "core/errors.h"
#include "vision/morphology.h"

namespace vgrasp {

namespace {

/// Median of the 8-bit grey levels under a non-zero mask (both of one size); -1 when the mask is empty.
int median_under(const cv::Mat& grey, const cv::Mat& mask) {
  std::array<long, 256> hist{};
  long n = 0;
  for (int y = 0; y < grey.rows; ++y) {
    const uchar* g = grey.ptr<uchar>(y);
    const uchar* m = mask.ptr<uchar>(y);
    for (int x = 0; x < grey.cols; ++x)
      if (m[x]) {
        ++hist[g[x]];
        ++n;
      }
  }
  if (n == 0) return -1;
  long acc = 0;
  for (int v = 0; v < 256; ++v) {
    acc += hist[static_cast<std::size_t>(v)];
    if (2 * acc >= n) return v;
  }
  return 255;
}

}  // namespace

Segmenter::Segmenter(const VisionConfig& cfg) : cfg_(cfg) {}

// Holes: zero pixels not connected (4-neighbours) to the outside of the region's box.
void Segmenter::fill_holes(cv::Mat& m) {
  tmp_.create(m.rows + 2, m.cols + 2, CV_8UC1);
  tmp_.setTo(0);
  m.copyTo(tmp_(cv::Rect(1, 1, m.cols, m.rows)));
  cv::floodFill(tmp_, cv::Point(0, 0), cv::Scalar(128), nullptr, cv::Scalar(0), cv::Scalar(0), 4);
  cv::compare(tmp_(cv::Rect(1, 1, m.cols, m.rows)), cv::Scalar(128), m, cv::CMP_NE);
}

// Keeps the 8-connected part of m that holds `seed` (if the seed is on it; else m stays).
void Segmenter::keep_component(cv::Mat& m, cv::Point seed) {
  if (!m.at<uchar>(seed)) return;
  keep_mask_.create(m.rows + 2, m.cols + 2, CV_8UC1);
  keep_mask_.setTo(0);
  cv::floodFill(m, keep_mask_, seed, cv::Scalar(), nullptr, cv::Scalar(0), cv::Scalar(0),
                8 | cv::FLOODFILL_MASK_ONLY | (255 << 8) | cv::FLOODFILL_FIXED_RANGE);
  keep_mask_(cv::Rect(1, 1, m.cols, m.rows)).copyTo(m);
}

// The growth to where the object ends: the object's grey is the median over the region,
// the background's the median over the ring 3-6 px outside it; the region takes in the
// pixels within edge_reach_px of it whose smoothed grey is still on the object's side of
// the level halfway between the two (connected to it), then is cleaned as the flood
// fill's region is. One distance transform gives both the ring and the reach.
void Segmenter::reach_edge(const cv::Mat& grey_roi, cv::Mat& m, cv::Point seed) {
  chamfer_distance(m, dist_, chamfer_scratch_);  // cv::distanceTransform's DIST_L2 3 x 3 values, in 1/65536 px
  std::array<long, 256> hf{}, hb{};
  long nf = 0, nb = 0;
  for (int y = 0; y < m.rows; ++y) {
    const uchar* g = grey_roi.ptr<uchar>(y);
    const uchar* in = m.ptr<uchar>(y);
    const std::int32_t* d = dist_.ptr<std::int32_t>(y);
    for (int x = 0; x < m.cols; ++x) {
      if (in[x]) {
        ++hf[g[x]];
        ++nf;
      } else if (d[x] > 3 * kChamferOne && d[x] <= 6 * kChamferOne) {
        ++hb[g[x]];
        ++nb;
      }
    }
  }
  auto median = [](const std::array<long, 256>& h, long n) {
    long acc = 0;
    for (int v = 0; v < 256; ++v)
      if (2 * (acc += h[static_cast<std::size_t>(v)]) >= n) return v;
    return 255;
  };
  if (nf == 0 || nb == 0) return;
  const int fg = median(hf, nf), bg = median(hb, nb);
  if (std::abs(fg - bg) < 4) return;  // no measurable contrast: keep the flood's edge
  const float level = 0.5f * static_cast<float>(fg + bg), sgn = fg > bg ? 1.f : -1.f;
  const std::int64_t reach = std::int64_t{cfg_.edge_reach_px} * kChamferOne;
  for (int y = 0; y < m.rows; ++y) {
    const uchar* g = smooth_.ptr<uchar>(y);
    uchar* in = m.ptr<uchar>(y);
    const std::int32_t* d = dist_.ptr<std::int32_t>(y);
    for (int x = 0; x < m.cols; ++x)
      if (!in[x] && d[x] <= reach && sgn * (static_cast<float>(g[x]) - level) > 0.f) in[x] = 255;
  }
  keep_component(m, seed);
  if (cfg_.median_size > 1) {
    majority_filter(m, grow_, cfg_.median_size, majority_scratch_);
    if (grow_.at<uchar>(seed)) grow_.copyTo(m);
  }
  if (cfg_.fill_holes) fill_holes(m);
}

namespace {

// A mask's area, first moments and bounding box (the sums cv::moments and cv::boundingRect
// give, exactly: integers).
struct RegionMoments {
  long long area = 0, sum_x = 0, sum_y = 0;
  int x_lo = 0, x_hi = -1, y_lo = 0, y_hi = -1;
};

// The moments of the non-zero pixels of `m`, in one pass.
RegionMoments region_moments(const cv::Mat& m) {
  RegionMoments r;
  r.x_lo = m.cols;
  r.y_lo = m.rows;
  for (int y = 0; y < m.rows; ++y) {
    const uchar* row = m.ptr<uchar>(y);
    long long n = 0, sx_row = 0;
    int first = -1, last = -1;
    for (int x = 0; x < m.cols; ++x)
      if (row[x]) {
        ++n;
        sx_row += x;
        if (first < 0) first = x;
        last = x;
      }
    if (n == 0) continue;
    r.area += n;
    r.sum_x += sx_row;
    r.sum_y += n * y;
    r.x_lo = std::min(r.x_lo, first);
    r.x_hi = std::max(r.x_hi, last);
    r.y_lo = std::min(r.y_lo, y);
    r.y_hi = y;
  }
  return r;
}

}  // namespace

const Segmentation& Segmenter::segment(const cv::Mat& grey, const Vec2& seed) {
  if (grey.empty() || grey.type() != CV_8UC1) throw InputError("segment: expected a non-empty 8-bit grey image");
  if (!std::isfinite(seed.x()) || !std::isfinite(seed.y())) throw InputError("seed: expected finite coordinates");
  const int sx = static_cast<int>(std::lround(seed.x()));
  const int sy = static_cast<int>(std::lround(seed.y()));
  if (sx < 0 || sy < 0 || sx >= grey.cols || sy >= grey.rows) {
    std::ostringstream os;
    os << "seed (" << seed.x() << ", " << seed.y() << ") lies outside the " << grey.cols << "x" << grey.rows
       << " image";
    throw InputError(os.str());
  }
  const int W = grey.cols, H = grey.rows;
  const bool fixed = cfg_.flood_range == "fixed";
  // The flood's reference grey: the median of a window at the seed. The flood starts at
  // the window's pixel nearest the seed whose grey lies within the tolerance of it.
  const cv::Rect win =
      cv::Rect(sx - cfg_.seed_window_px / 2, sy - cfg_.seed_window_px / 2, cfg_.seed_window_px, cfg_.seed_window_px) &
      cv::Rect(0, 0, W, H);
  int ref = grey.at<uchar>(sy, sx);
  cv::Point start(sx, sy);
  if (fixed && win.area() > 1) {
    tmp_.create(win.size(), CV_8UC1);
    tmp_.setTo(255);
    ref = median_under(grey(win), tmp_);
    int best = -1;
    for (int y = win.y; y < win.y + win.height; ++y)
      for (int x = win.x; x < win.x + win.width; ++x) {
        if (std::abs(static_cast<int>(grey.at<uchar>(y, x)) - ref) > cfg_.flood_tolerance) continue;
        const int d = (x - sx) * (x - sx) + (y - sy) * (y - sy);
        if (best < 0 || d < best) {
          best = d;
          start = cv::Point(x, y);
        }
      }
  }
  flood_mask_.create(H + 2, W + 2, CV_8UC1);
  flood_mask_.setTo(0);
  int flags = cfg_.connectivity | cv::FLOODFILL_MASK_ONLY | (255 << 8);
  if (fixed) flags |= cv::FLOODFILL_FIXED_RANGE;
  const int g0 = grey.at<uchar>(start);
  const cv::Scalar lo(fixed ? g0 - (ref - cfg_.flood_tolerance) : cfg_.flood_tolerance);
  const cv::Scalar up(fixed ? (ref + cfg_.flood_tolerance) - g0 : cfg_.flood_tolerance);
  cv::Rect box;
  cv::floodFill(grey, flood_mask_, start, cv::Scalar(), &box, lo, up, flags);
  auto reaches_border = [W, H](const cv::Rect& b) {
    return b.x <= 0 || b.y <= 0 || b.x + b.width >= W || b.y + b.height >= H;
  };
  auto border_error = [&]() {
    std::ostringstream os;
    os << "the region grown from seed (" << sx << ", " << sy << ") reaches the image border: the seed lies on the"
       << " background, or the object is cut by the image's edge (seed grey "
       << static_cast<int>(grey.at<uchar>(sy, sx)) << ", tolerance " << cfg_.flood_tolerance << ")";
    return InputError(os.str());
  };
  if (reaches_border(box)) throw border_error();
  Segmentation& r = result_;
  r.seed_grey = grey.at<uchar>(sy, sx);
  r.reference_grey = ref;
  // Work on the region's neighbourhood only: the rest of the mask is zero.
  const int reach = cfg_.edge_reach_px > 0 ? std::max(cfg_.edge_reach_px, 6) + 2 : 0;
  const int m = cfg_.median_size / 2 + 1 + reach;
  const cv::Rect roi = (box + cv::Size(2 * m, 2 * m) - cv::Point(m, m)) & cv::Rect(0, 0, W, H);
  const cv::Point seed_roi = start - roi.tl();
  const cv::Mat region = flood_mask_(roi + cv::Point(1, 1));
  if (cfg_.median_size > 1) {
    majority_filter(region, work_, cfg_.median_size, majority_scratch_);
  } else {
    region.copyTo(work_);
  }
  // The filter can split a thin region; keep the part that holds the seed, or,
  // if the seed pixel itself was filtered away, keep the region as it stands.
  keep_component(work_, seed_roi);
  if (cfg_.fill_holes) fill_holes(work_);
  if (cfg_.edge_reach_px > 0 && work_.at<uchar>(seed_roi)) {
    const cv::Mat grey_roi = grey(roi);
    const double sigma = cfg_.smoothing_sigma_px;
    if (sigma > 0) {
      const int k = 2 * static_cast<int>(std::ceil(3 * sigma)) + 1;
      cv::GaussianBlur(grey_roi, smooth_, cv::Size(k, k), sigma, sigma, cv::BORDER_REPLICATE);
    } else {
      grey_roi.copyTo(smooth_);
    }
    reach_edge(grey_roi, work_, seed_roi);
  }
  const RegionMoments mo = region_moments(work_);
  const long long area = mo.area;
  r.area_px = area;
  if (r.area_px < cfg_.min_area_px || area == 0) {
    std::ostringstream os;
    os << "the region grown from seed (" << sx << ", " << sy << ") has " << r.area_px
       << " px, fewer than vision.min_area_px = " << cfg_.min_area_px << ": too small to grasp";
    throw InputError(os.str());
  }
  r.bbox = cv::Rect(mo.x_lo, mo.y_lo, mo.x_hi - mo.x_lo + 1, mo.y_hi - mo.y_lo + 1) + roi.tl();
  if (reaches_border(r.bbox)) throw border_error();
  r.centroid = Vec2(roi.x + static_cast<double>(mo.sum_x) / static_cast<double>(area),
                    roi.y + static_cast<double>(mo.sum_y) / static_cast<double>(area));
  r.mask.create(H, W, CV_8UC1);
  r.mask.setTo(0);
  work_.copyTo(r.mask(roi));
  return r;
}

}  // namespace vgrasp
