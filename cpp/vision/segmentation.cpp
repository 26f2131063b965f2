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

/// Median of an 8-bit grey image's pixels.
int median_of(const cv::Mat& grey) {
  std::array<long, 256> hist{};
  for (int y = 0; y < grey.rows; ++y) {
    const uchar* g = grey.ptr<uchar>(y);
    for (int x = 0; x < grey.cols; ++x) ++hist[g[x]];
  }
  const long n = static_cast<long>(grey.total());
  long acc = 0;
  for (int v = 0; v < 256; ++v) {
    acc += hist[static_cast<std::size_t>(v)];
    if (2 * acc >= n) return v;
  }
  return 255;
}

/// The lowest grey level whose cumulative count reaches half of n.
int median(const std::array<long, 256>& h, long n) {
  long acc = 0;
  for (int v = 0; v < 256; ++v)
    if (2 * (acc += h[static_cast<std::size_t>(v)]) >= n) return v;
  return 255;
}

}  // namespace

Segmenter::Segmenter(const VisionConfig& cfg)
    : cfg_(cfg),
      ring_inner_(chamfer_shape(std::int64_t{3} * kChamferOne)),
      ring_outer_(chamfer_shape(std::int64_t{6} * kChamferOne)),
      reach_shape_(chamfer_shape(std::int64_t{std::max(cfg.edge_reach_px, 0)} * kChamferOne)) {}

// The majority filter (vision.median_size) of m, into out (both in the roi's frame). Only
// the region's box and a pixel around it are filtered: outside the box a window holds at
// most median_size / 2 of its columns (or rows), less than half, so the filter leaves
// nothing there; the pixel of margin (zero, or the roi's edge where the image clips it)
// makes the window's replicated border what the whole roi's would be.
void Segmenter::majority(RunMask& m, RunMask& out) {
  const RunMoments mo = run_moments(m);
  if (mo.area == 0) {
    out.reset(m.width(), m.height());
    for (int y = 0; y < m.height(); ++y) out.end_row();
    return;
  }
  const cv::Rect sub = cv::Rect(mo.x_lo - 1, mo.y_lo - 1, mo.x_hi - mo.x_lo + 3, mo.y_hi - mo.y_lo + 3) &
                       cv::Rect(0, 0, m.width(), m.height());
  // The two byte images over storage kept between calls (the box changes from call to
  // call, and between the two filterings of one).
  const std::size_t area = static_cast<std::size_t>(sub.area());
  if (paint_buf_.size() < area) paint_buf_.resize(area), filtered_buf_.resize(area);
  paint_ = cv::Mat(sub.size(), CV_8UC1, paint_buf_.data());
  filtered_ = cv::Mat(sub.size(), CV_8UC1, filtered_buf_.data());
  paint_.setTo(0);
  m.paint(paint_, -sub.x, -sub.y);
  majority_filter(paint_, filtered_, cfg_.median_size, majority_scratch_);
  out.from_bytes(filtered_, sub.x, sub.y, m.width(), m.height());
}

// The growth to where the object ends: the object's grey is the median over the region,
// the background's the median over the ring 3-6 px outside it; the region takes in the
// pixels within edge_reach_px of it whose smoothed grey is still on the object's side of
// the level halfway between the two (connected to it), then is cleaned as the flood
// fill's region is. The distances are OpenCV's 3 x 3 chamfer metric (cv::distanceTransform's
// DIST_L2 3 x 3 values): the pixels within d of the region are the region dilated by
// chamfer_shape(d), so the ring and the reach are dilations of the region's runs.
void Segmenter::reach_edge(const cv::Mat& grey_roi, cv::Point seed) {
  RunMask& m = region_;
  RunScratch& s = run_scratch_;
  const int w = m.width(), h = m.height();
  morph(m, ring_inner_, false, 0, 0, w, h, near_, s);
  morph(m, ring_outer_, false, 0, 0, w, h, ring_, s);
  std::array<long, 256> hf{}, hb{};
  long nf = 0, nb = 0;
  // The region's histogram in four parts (pixel x into part x % 4), so that runs of one
  // grey level do not wait on one counter.
  std::array<std::array<std::uint32_t, 256>, 4> parts{};
  for (int y = 0; y < h; ++y) {
    const uchar* g = grey_roi.ptr<uchar>(y);
    for (const Run* r = m.begin(y); r != m.end(y); ++r) {
      nf += r->x1 - r->x0;
      int x = r->x0;
      for (; x + 4 <= r->x1; x += 4) {
        ++parts[0][g[x]];
        ++parts[1][g[x + 1]];
        ++parts[2][g[x + 2]];
        ++parts[3][g[x + 3]];
      }
      for (; x < r->x1; ++x) ++parts[0][g[x]];
    }
    for_each_difference(ring_, near_, y, [&](int x0, int x1) {
      nb += x1 - x0;
      for (int x = x0; x < x1; ++x) ++hb[g[x]];
    });
  }
  for (int v = 0; v < 256; ++v)
    for (const auto& p : parts) hf[static_cast<std::size_t>(v)] += p[static_cast<std::size_t>(v)];
  if (nf == 0 || nb == 0) return;
  const int fg = median(hf, nf), bg = median(hb, nb);
  if (std::abs(fg - bg) < 4) return;  // no measurable contrast: keep the flood's edge
  // The object's side of the level (fg + bg) / 2, sgn (grey - level) > 0 with sgn the sign
  // of fg - bg: grey above it for a bright object, below it for a dark one (fg + bg >= 4
  // then), as a range of grey levels.
  const int sum = fg + bg;
  const unsigned char side_lo = static_cast<unsigned char>(fg > bg ? sum / 2 + 1 : 0);
  const unsigned char side_hi = static_cast<unsigned char>(fg > bg ? 255 : (sum - 1) / 2);
  // The region's pixels and those of the reach (a dilation: it holds the region) on the
  // object's side, row by row in increasing x.
  morph(m, reach_shape_, false, 0, 0, w, h, reach_, s);
  RunMask& grown = filtered_runs_;
  grown.reset(w, h);
  for (int y = 0; y < h; ++y) {
    const GreyRange side{smooth_.ptr<uchar>(y), side_lo, static_cast<unsigned char>(side_hi - side_lo)};
    const Run* in = m.begin(y);
    const Run* in_end = m.end(y);
    for (const Run* z = reach_.begin(y); z != reach_.end(y); ++z) {
      int x = z->x0;
      while (x < z->x1) {
        if (in != in_end && in->x0 <= x) {  // a run of the region
          grown.add_run(in->x0, in->x1);
          x = in->x1;
          ++in;
          continue;
        }
        const int stop = in != in_end ? std::min(z->x1, in->x0) : z->x1;
        while ((x = side.next(x, stop, true)) < stop) {
          const int x1 = side.next(x, stop, false);
          grown.add_run(x, x1);
          x = x1;
        }
      }
    }
    grown.end_row();
  }
  m.swap(grown);
  keep_component(m, seed.x, seed.y, s);
  if (cfg_.median_size > 1) {
    majority(m, filtered_runs_);
    if (filtered_runs_.test(seed.x, seed.y)) m.swap(filtered_runs_);
  }
  if (cfg_.fill_holes) fill_holes(m, s);
}

// The flood's reference grey `ref`: the median of a window at the seed (the seed pixel's
// grey with a floating range or a 1-pixel window). The flood starts at the window's pixel
// nearest the seed whose grey lies within the tolerance of it.
cv::Point Segmenter::flood_start(const cv::Mat& grey, int sx, int sy, bool fixed, int& ref) const {
  const cv::Rect win =
      cv::Rect(sx - cfg_.seed_window_px / 2, sy - cfg_.seed_window_px / 2, cfg_.seed_window_px, cfg_.seed_window_px) &
      cv::Rect(0, 0, grey.cols, grey.rows);
  ref = grey.at<uchar>(sy, sx);
  cv::Point start(sx, sy);
  if (fixed && win.area() > 1) {
    ref = median_of(grey(win));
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
  return start;
}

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
  int ref = 0;
  const cv::Point start = flood_start(grey, sx, sy, fixed, ref);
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
  cv::Rect box;
  if (fixed) {  // cv::floodFill's region with FLOODFILL_FIXED_RANGE, as runs and without its mask
    if (!flood_fill(grey, start, ref - cfg_.flood_tolerance, ref + cfg_.flood_tolerance, cfg_.connectivity, flood_, box,
                    flood_scratch_))
      throw border_error();
  } else {
    // The fill's mask is cleared where the last fill set it (all of it when new).
    if (flood_mask_.rows != H + 2 || flood_mask_.cols != W + 2) {
      flood_mask_.create(H + 2, W + 2, CV_8UC1);
      flood_mask_.setTo(0);
    } else if (!flood_dirty_.empty()) {
      flood_mask_(flood_dirty_).setTo(0);
    }
    const int flags = cfg_.connectivity | cv::FLOODFILL_MASK_ONLY | (255 << 8);
    const cv::Scalar tol(cfg_.flood_tolerance);
    flood_dirty_ = cv::Rect(1, 1, W, H);  // should the fill throw
    cv::floodFill(grey, flood_mask_, start, cv::Scalar(), &box, tol, tol, flags);
    flood_dirty_ = box + cv::Point(1, 1);
  }
  if (reaches_border(box)) throw border_error();
  Segmentation& r = result_;
  r.seed_grey = grey.at<uchar>(sy, sx);
  r.reference_grey = ref;
  // Work on the region's neighbourhood only: the rest of the mask is zero.
  const int reach = cfg_.edge_reach_px > 0 ? std::max(cfg_.edge_reach_px, 6) + 2 : 0;
  const int m = cfg_.median_size / 2 + 1 + reach;
  const cv::Rect roi = (box + cv::Size(2 * m, 2 * m) - cv::Point(m, m)) & cv::Rect(0, 0, W, H);
  const cv::Point seed_roi = start - roi.tl();
  if (fixed)
    region_.crop(flood_, roi);
  else
    region_.from_bytes(flood_mask_(roi + cv::Point(1, 1)));
  RunScratch& rs = run_scratch_;
  if (cfg_.median_size > 1) {
    majority(region_, filtered_runs_);
    region_.swap(filtered_runs_);
  }
  // The filter can split a thin region; keep the part that holds the seed, or,
  // if the seed pixel itself was filtered away, keep the region as it stands.
  keep_component(region_, seed_roi.x, seed_roi.y, rs);
  if (cfg_.fill_holes) fill_holes(region_, rs);
  if (cfg_.edge_reach_px > 0 && region_.test(seed_roi.x, seed_roi.y)) {
    const cv::Mat grey_roi = grey(roi);
    const double sigma = cfg_.smoothing_sigma_px;
    if (sigma > 0) {
      const int k = 2 * static_cast<int>(std::ceil(3 * sigma)) + 1;
      cv::GaussianBlur(grey_roi, smooth_, cv::Size(k, k), sigma, sigma, cv::BORDER_REPLICATE);
    } else {
      grey_roi.copyTo(smooth_);
    }
    reach_edge(grey_roi, seed_roi);
  }
  const RunMoments mo = run_moments(region_);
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
  // The full-size mask: cleared where the last call set it (all of it when new), then the
  // region's runs.
  r.mask.create(H, W, CV_8UC1);
  if (r.mask.data != mask_data_ || r.mask.size() != mask_size_) {
    r.mask.setTo(0);
    mask_data_ = r.mask.data;
    mask_size_ = r.mask.size();
  } else if (!mask_dirty_.empty()) {
    r.mask(mask_dirty_).setTo(0);
  }
  region_.paint(r.mask, roi.x, roi.y);
  mask_dirty_ = r.bbox;
  return r;
}

}  // namespace vgrasp
