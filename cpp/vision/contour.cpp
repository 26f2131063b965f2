#include "vision/contour.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "core/errors.h"

namespace vgrasp {

// ---------------------------------------------------------------------------------
// Contour: conventions, resampling, normals

Contour Contour::from_outline(const Polygon& outline, const Vec2& centroid, double spacing_px, double normal_width_px) {
  if (!(spacing_px > 0)) throw InputError("contour: the sample spacing must be positive");
  if (!std::isfinite(centroid.x()) || !std::isfinite(centroid.y())) throw InputError("contour: non-finite centroid");
  Polygon p;
  p.reserve(outline.size());
  for (std::size_t i = 0; i < outline.size(); ++i) {
    const Vec2& q = outline[i];
    if (!std::isfinite(q.x()) || !std::isfinite(q.y()))
      throw InputError("contour: point " + std::to_string(i) + " is not finite (NaN or infinite)");
    if (p.empty() || (q - p.back()).norm() > 1e-9) p.push_back(q);
  }
  while (p.size() > 1 && (p.front() - p.back()).norm() <= 1e-9) p.pop_back();
  if (p.size() < 3) throw InputError("contour: expected at least 3 distinct points, got " + std::to_string(p.size()));
  const double area = signed_area(p);
  if (std::abs(area) < 1e-9) throw InputError("contour: the outline encloses no area");
  if (area > 0) std::reverse(p.begin(), p.end());  // make it counter-clockwise as displayed (negative area)

  std::size_t start = 0;
  for (std::size_t i = 1; i < p.size(); ++i)
    if (p[i].y() < p[start].y() || (p[i].y() == p[start].y() && p[i].x() < p[start].x())) start = i;
  std::rotate(p.begin(), p.begin() + static_cast<std::ptrdiff_t>(start), p.end());

  const double L = perimeter(p);
  // Planning cost grows with the samples (fingertip-fit table, trajectories); an outline
  // longer than a camera image allows is refused with the setting that would fit it.
  constexpr double kMaxSamples = 20000;
  if (!(L / spacing_px <= kMaxSamples)) {
    std::ostringstream os;
    const double need = std::ceil(L / kMaxSamples);
    os << "contour: " << L << " px of outline at " << spacing_px << " px spacing would need more than " << kMaxSamples
       << " samples; ";
    if (need <= 1000)
      os << "set vision.sample_spacing_px to at least " << need << " or give the outline in image pixels";
    else
      os << "the outline is far larger than a camera image: give it in image pixels";
    throw InputError(os.str());
  }
  const std::size_t N = std::max<std::size_t>(16, static_cast<std::size_t>(std::lround(L / spacing_px)));
  const double step = L / static_cast<double>(N);

  Contour c;
  c.centroid_ = centroid;
  c.length_ = L;
  c.points_.resize(N);
  std::size_t seg = 0;
  double seg_start = 0.0;  // arc length at p[seg]
  double seg_len = (p[1] - p[0]).norm();
  for (std::size_t k = 0; k < N; ++k) {
    const double target = step * static_cast<double>(k);
    while (seg + 1 < p.size() && seg_start + seg_len < target) {
      seg_start += seg_len;
      ++seg;
      seg_len = (p[(seg + 1) % p.size()] - p[seg]).norm();
    }
    const double t = seg_len > 0 ? std::clamp((target - seg_start) / seg_len, 0.0, 1.0) : 0.0;
    c.points_[k] = p[seg] + t * (p[(seg + 1) % p.size()] - p[seg]);
  }

  // Tangent: chord over normal_width_px of arc; the outward normal is the tangent
  // rotated by +90 degrees in the y-down frame: n = (-t_y, t_x).
  const long h = std::max<long>(1, std::lround(0.5 * normal_width_px / step));
  const long n = static_cast<long>(N);
  c.normals_.resize(N);
  for (long k = 0; k < n; ++k) {
    const Vec2 t =
        c.points_[static_cast<std::size_t>((k + h) % n)] - c.points_[static_cast<std::size_t>((k - h % n + n) % n)];
    const double len = t.norm();
    c.normals_[static_cast<std::size_t>(k)] = len > 0 ? Vec2(-t.y() / len, t.x() / len) : Vec2(0, 0);
  }
  for (std::size_t k = 0; k < N; ++k)  // a zero chord (degenerate outline): borrow a neighbour's normal
    if (c.normals_[k].squaredNorm() == 0)
      c.normals_[k] = c.normals_[(k + 1) % N].squaredNorm() > 0 ? c.normals_[(k + 1) % N] : Vec2(0, -1);

  c.max_r_ = 0;
  c.min_r_ = std::numeric_limits<double>::infinity();
  for (const Vec2& q : c.points_) {
    const double r = (q - centroid).norm();
    c.max_r_ = std::max(c.max_r_, r);
    c.min_r_ = std::min(c.min_r_, r);
  }
  return c;
}

Vec2 Contour::point_at(double s) const {
  std::size_t k, k1;
  double t;
  locate(s, k, k1, t);
  return (1.0 - t) * points_[k] + t * points_[k1];
}

Vec2 Contour::normal_at(double s) const {
  std::size_t k, k1;
  double t;
  locate(s, k, k1, t);
  const Vec2 n = (1.0 - t) * normals_[k] + t * normals_[k1];
  const double len = n.norm();
  return len > 0 ? Vec2(n / len) : normals_[k];
}

// ---------------------------------------------------------------------------------
// ContourExtractor: sub-pixel isoline by marching squares

ContourExtractor::ContourExtractor(const VisionConfig& cfg) : cfg_(cfg) {}

Contour ContourExtractor::extract(const cv::Mat& grey, const Segmentation& seg) {
  if (grey.empty() || grey.type() != CV_8UC1) throw InputError("contour: expected a non-empty 8-bit grey image");
  if (seg.mask.size() != grey.size()) throw InputError("contour: the mask and the image differ in size");
  const double sigma = cfg_.smoothing_sigma_px;
  const int band = static_cast<int>(std::ceil(cfg_.band_px));
  const int pad = band + 4 + static_cast<int>(std::ceil(3 * sigma));
  const cv::Rect roi =
      (seg.bbox + cv::Size(2 * pad, 2 * pad) - cv::Point(pad, pad)) & cv::Rect(0, 0, grey.cols, grey.rows);
  if (roi.width < 3 || roi.height < 3) throw InputError("contour: the region is too small for a boundary");

  const IsoLevel iso = prepare_fields(grey, seg, roi, band, sigma);
  link_isoline(roi, iso);
  trace_outer_boundary(roi);
  if (raw_.size() < 3) throw InputError("contour: no closed object boundary was found");
  return Contour::from_outline(raw_, seg.centroid, cfg_.sample_spacing_px, cfg_.normal_width_px);
}

// The smoothed grey field of the ROI, the band's masks, and the level halfway between the
// object's grey next to its edge and the background's.
ContourExtractor::IsoLevel ContourExtractor::prepare_fields(const cv::Mat& grey, const Segmentation& seg,
                                                            const cv::Rect& roi, int band, double sigma) {
  grey(roi).convertTo(field_, CV_32F);
  if (sigma > 0) {
    const int k = 2 * static_cast<int>(std::ceil(3 * sigma)) + 1;
    cv::GaussianBlur(field_, smooth_, cv::Size(k, k), sigma, sigma, cv::BORDER_REPLICATE);
  } else {
    field_.copyTo(smooth_);
  }
  const cv::Mat mask = seg.mask(roi);
  // Elliptic kernels of 2 band + 1 and 2 band + 7 px (the same pixels as cv::erode / cv::dilate).
  const int kb = 2 * band + 1, kr = 2 * band + 7;
  morph_.apply(seg.mask, roi, kb, true, inner_);
  morph_.apply(seg.mask, roi, kb, false, outer_);
  morph_.apply(seg.mask, roi, kr, false, ring_);
  cv::bitwise_and(ring_, ~outer_, ring_);
  // The object's grey next to its edge (a ring just inside, as the background's just
  // outside): filled holes, print and texture deeper inside do not move the level.
  morph_.apply(seg.mask, roi, kr, true, tmp_);
  cv::bitwise_and(inner_, ~tmp_, tmp_);
  const bool has_ring = cv::countNonZero(tmp_) > 0;
  const bool has_inner = has_ring || cv::countNonZero(inner_) > 0;
  fg_ = cv::mean(smooth_, has_ring ? tmp_ : has_inner ? inner_ : mask)[0];
  bg_ = cv::mean(smooth_, ring_)[0];
  const double contrast = fg_ - bg_;
  if (std::abs(contrast) < 4.0)
    throw InputError("contour: the object and the background differ by less than 4 grey levels");
  IsoLevel iso;
  iso.level = static_cast<float>(0.5 * (fg_ + bg_));
  iso.sgn = contrast > 0 ? 1.f : -1.f;
  iso.clamp = static_cast<float>(0.5 * std::abs(contrast));
  return iso;
}

// Marching squares over the band's cells: every crossing of the isoline with a cell edge
// (edge_t_), and each edge's successor along the isoline (next_, the edges set in set_).
void ContourExtractor::link_isoline(const cv::Rect& roi, const IsoLevel& iso) {
  const float level = iso.level, sgn = iso.sgn, clamp = iso.clamp;
  // Field: positive inside. Grey levels inside the band (outer and not inner), clamped
  // values elsewhere, negative on the ROI's outer ring so that every isoline closes.
  // Only cells with a band pixel at a corner can hold a crossing (an inner pixel is never
  // next to one outside the outer mask), so only those are visited: the cost follows the
  // outline, not the region's area.
  const int w = roi.width, h = roi.height;
  auto F = [&](int x, int y) -> float {
    if (y == 0 || y == h - 1 || x == 0 || x == w - 1 || !outer_.ptr<uchar>(y)[x]) return -clamp;
    if (inner_.ptr<uchar>(y)[x]) return clamp;
    return std::clamp(sgn * (smooth_.ptr<float>(y)[x] - level), -clamp, clamp);
  };

  const std::size_t n_edges = 2 * static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  if (next_.size() < n_edges) {  // between calls every entry is -1 (tracing resets what it visits)
    next_.assign(n_edges, -1);
    edge_t_.resize(n_edges);
  }
  set_.clear();
  auto H = [w](int x, int y) { return 2 * (y * w + x); };
  auto V = [w](int x, int y) { return 2 * (y * w + x) + 1; };
  auto crossing = [](float f0, float f1) { return static_cast<double>(f0) / (static_cast<double>(f0) - f1); };

  band_.resize(2 * static_cast<std::size_t>(w) + 8);
  uchar* b0 = band_.data();
  uchar* b1 = band_.data() + w + 4;
  auto band_row = [&](int y, uchar* b) {
    const uchar* in = inner_.ptr<uchar>(y);
    const uchar* out = outer_.ptr<uchar>(y);
    for (int x = 0; x < w; ++x) b[x] = static_cast<uchar>(out[x] & ~in[x]);
  };
  band_row(0, b0);
  active_.resize(static_cast<std::size_t>(w) + 8);
  for (int y = 0; y + 1 < h; ++y) {
    band_row(y + 1, b1);
    uchar* act = active_.data();
    for (int x = 0; x + 1 < w; ++x) act[x] = static_cast<uchar>(b0[x] | b0[x + 1] | b1[x] | b1[x + 1]);
    std::fill(act + (w - 1), act + w + 8, uchar{0});
    for (int x = 0; x + 1 < w; ++x) {
      if ((x & 7) == 0) {  // skip eight inactive cells at a time
        std::uint64_t word;
        std::memcpy(&word, act + x, 8);
        if (word == 0) {
          x += 7;
          continue;
        }
      }
      if (!act[x]) continue;
      const float a = F(x, y), b = F(x + 1, y), c = F(x + 1, y + 1), d = F(x, y + 1);
      const int code = (a > 0) | ((b > 0) << 1) | ((c > 0) << 2) | ((d > 0) << 3);
      if (code == 0 || code == 15) continue;
      // Edges in clockwise order as displayed: top (a->b), right (b->c), bottom (c->d), left (d->a).
      const float from[4] = {a, b, c, d};
      const float to[4] = {b, c, d, a};
      const int ids[4] = {H(x, y), V(x + 1, y), H(x, y + 1), V(x, y)};
      int entry[2], exit_[2], ne = 0, nx = 0;
      int order[4];  // +1 entry, -1 exit, 0 none
      for (int e = 0; e < 4; ++e) {
        const bool i0 = from[e] > 0, i1 = to[e] > 0;
        order[e] = 0;
        if (i0 == i1) continue;
        // Crossing point on the canonical edge (left/top end first), identical from both cells.
        const float f0 = e == 0 || e == 3 ? a : e == 1 ? b : d;  // top a-b, right b-c, bottom d-c, left a-d
        const float f1 = e == 0 ? b : e == 3 ? d : c;
        edge_t_[static_cast<std::size_t>(ids[e])] = static_cast<float>(crossing(f0, f1));
        if (!i0 && i1) {
          order[e] = 1;
          entry[ne++] = e;
        } else {
          order[e] = -1;
          exit_[nx++] = e;
        }
      }
      auto link = [&](int from_id, int to_id) {
        next_[static_cast<std::size_t>(from_id)] = to_id;
        set_.push_back(from_id);
      };
      if (ne == 1) {
        link(ids[entry[0]], ids[exit_[0]]);
      } else {  // saddle: the mean decides whether the inside corners join through the centre
        const bool centre_inside = (a + b + c + d) > 0;
        for (int i = 0; i < 2; ++i) {
          const int e = entry[i];
          int f = e;
          do f = centre_inside ? (f + 3) % 4 : (f + 1) % 4;
          while (order[f] != -1);
          link(ids[e], ids[f]);
        }
      }
    }
    std::swap(b0, b1);
  }
}

// Traces every loop of next_ into raw_, keeping the outer boundary.
void ContourExtractor::trace_outer_boundary(const cv::Rect& roi) {
  const int w = roi.width;
  const double ox = roi.x, oy = roi.y;
  // Trace every loop (from its smallest edge id, as a scan of all edges would); keep the
  // outer boundary: the largest counter-clockwise loop. Tracing resets what it visits.
  std::sort(set_.begin(), set_.end());
  raw_.clear();
  double best_area = 0.0;
  for (const int id_start : set_) {
    const std::size_t id0 = static_cast<std::size_t>(id_start);
    if (next_[id0] < 0) continue;
    loop_.clear();
    std::size_t id = id0;
    bool closed = false;
    while (true) {
      const int nx = next_[id];
      if (nx < 0) break;
      const std::size_t cell = id / 2;
      const double ex = ox + static_cast<double>(cell % static_cast<std::size_t>(w));
      const double ey = oy + static_cast<double>(cell / static_cast<std::size_t>(w));
      const double t = edge_t_[id];
      loop_.push_back(id % 2 == 0 ? Vec2(ex + t, ey) : Vec2(ex, ey + t));
      next_[id] = -1;
      id = static_cast<std::size_t>(nx);
      if (id == id0) {
        closed = true;
        break;
      }
    }
    if (!closed || loop_.size() < 3) continue;
    const double a = signed_area(loop_);
    if (a < best_area) {
      best_area = a;
      raw_.swap(loop_);
    }
  }
}

}  // namespace vgrasp
