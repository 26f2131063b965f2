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
  auto after = [&p](std::size_t i) { return i + 1 < p.size() ? i + 1 : 0; };  // (i + 1) % size, no division
  for (std::size_t k = 0; k < N; ++k) {
    const double target = step * static_cast<double>(k);
    while (seg + 1 < p.size() && seg_start + seg_len < target) {
      seg_start += seg_len;
      ++seg;
      seg_len = (p[after(seg)] - p[seg]).norm();
    }
    const double t = seg_len > 0 ? std::clamp((target - seg_start) / seg_len, 0.0, 1.0) : 0.0;
    c.points_[k] = p[seg] + t * (p[after(seg)] - p[seg]);
  }

  // Tangent: chord over normal_width_px of arc; the outward normal is the tangent
  // rotated by +90 degrees in the y-down frame: n = (-t_y, t_x).
  const long h = std::max<long>(1, std::lround(0.5 * normal_width_px / step));
  const long n = static_cast<long>(N);
  c.normals_.resize(N);
  const long hn = h % n;
  for (long k = 0; k < n; ++k) {  // samples k + h and k - h, wrapped (without a division each)
    const long ka = k + hn >= n ? k + hn - n : k + hn, kb = k - hn < 0 ? k - hn + n : k - hn;
    const Vec2 t = c.points_[static_cast<std::size_t>(ka)] - c.points_[static_cast<std::size_t>(kb)];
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
  // Elliptic kernels of 2 band + 1 and 2 band + 7 px, the pixels cv::erode / cv::dilate
  // give on the mask's ROI: the mask's runs over the ROI and the larger kernel's reach
  // around it (pixels beyond the image count as neutral).
  if (shapes_band_ != band) {
    band_shape_ = ellipse_shape(2 * band + 1);
    ring_shape_ = ellipse_shape(2 * band + 7);
    shapes_band_ = band;
  }
  const int r = band + 3, w = roi.width, h = roi.height;
  const cv::Rect around = (roi + cv::Size(2 * r, 2 * r) - cv::Point(r, r)) & cv::Rect(0, 0, grey.cols, grey.rows);
  mask_.from_bytes(seg.mask(around));
  const int ox = roi.x - around.x, oy = roi.y - around.y;
  RunScratch& s = run_scratch_;
  morph(mask_, band_shape_, true, ox, oy, w, h, inner_, s);
  morph(mask_, band_shape_, false, ox, oy, w, h, outer_, s);
  morph(mask_, ring_shape_, false, ox, oy, w, h, far_, s);
  // The object's grey next to its edge (a ring just inside, as the background's just
  // outside): filled holes, print and texture deeper inside do not move the level.
  morph(mask_, ring_shape_, true, ox, oy, w, h, core_, s);
  // Means over rings of the ROI as cv::mean takes them: in raster order, summed in double.
  double sum = 0;
  long n = 0;
  auto add = [&](int y) {
    const float* f = smooth_.ptr<float>(y);
    return [&n, &sum, f](int x0, int x1) {
      n += x1 - x0;
      for (int x = x0; x < x1; ++x) sum += f[x];
    };
  };
  auto mean = [&]() { return n > 0 ? sum * (1. / static_cast<double>(n)) : 0.0; };
  for (int y = 0; y < h; ++y) for_each_difference(inner_, core_, y, add(y));  // inner and not core
  if (n == 0) {  // no ring: all the inner mask, or else all the mask
    for (int y = 0; y < h; ++y)
      for (const Run* q = inner_.begin(y); q != inner_.end(y); ++q) add(y)(q->x0, q->x1);
    if (n == 0)
      for (int y = 0; y < h; ++y)
        for (const Run* q = mask_.begin(y + oy); q != mask_.end(y + oy); ++q)
          if (std::max(q->x0, ox) < std::min(q->x1, ox + w))
            add(y)(std::max(q->x0, ox) - ox, std::min(q->x1, ox + w) - ox);
  }
  fg_ = mean();
  sum = 0, n = 0;
  for (int y = 0; y < h; ++y) for_each_difference(far_, outer_, y, add(y));  // far and not outer
  bg_ = mean();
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
  band_.reset(w, h);
  for (int y = 0; y < h; ++y) {
    for_each_difference(outer_, inner_, y, [&](int x0, int x1) { band_.add_run(x0, x1); });
    band_.end_row();
  }
  // The field of row y at columns x0 .. x1: -clamp, clamp on the inner mask, the grey
  // level on the band; -clamp on the ROI's edge.
  auto field_row = [&](int y, int x0, int x1, float* f) {
    std::fill(f + x0, f + x1 + 1, -clamp);
    if (y == 0 || y == h - 1) return;
    for (const Run* q = inner_.begin(y); q != inner_.end(y); ++q) {
      const int a = std::max(q->x0, x0), b = std::min(q->x1, x1 + 1);
      if (a < b) std::fill(f + a, f + b, clamp);
    }
    const float* g = smooth_.ptr<float>(y);
    for (const Run* q = band_.begin(y); q != band_.end(y); ++q) {
      const int a = std::max(q->x0, x0), b = std::min(q->x1, x1 + 1);
      for (int x = a; x < b; ++x) f[x] = std::clamp(sgn * (g[x] - level), -clamp, clamp);
    }
    if (x0 == 0) f[0] = -clamp;
    if (x1 == w - 1) f[w - 1] = -clamp;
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

  f0_.resize(static_cast<std::size_t>(w));
  f1_.resize(static_cast<std::size_t>(w));
  float* fa = f0_.data();
  float* fb = f1_.data();
  for (int y = 0; y + 1 < h; ++y) {
    // The cells x .. x + 1 with a band pixel at a corner: each band run a .. b - 1 of
    // rows y and y + 1 makes cells a - 1 .. b - 1 (within 0 .. w - 2).
    cells_.clear();
    const Run *p = band_.begin(y), *pe = band_.end(y), *q = band_.begin(y + 1), *qe = band_.end(y + 1);
    while (p != pe || q != qe) {
      const Run* t = (q == qe || (p != pe && p->x0 <= q->x0)) ? p++ : q++;
      const int a = std::max(t->x0 - 1, 0), b = std::min(t->x1, w - 1);
      if (a >= b) continue;
      if (!cells_.empty() && cells_.back().x1 >= a)
        cells_.back().x1 = std::max(cells_.back().x1, b);
      else
        RunMask::push(cells_, a, b);
    }
    for (const Run& cr : cells_) {
      field_row(y, cr.x0, cr.x1, fa);
      field_row(y + 1, cr.x0, cr.x1, fb);
      for (int x = cr.x0; x < cr.x1; ++x) {
        const float a = fa[x], b = fa[x + 1], c = fb[x + 1], d = fb[x];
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
    }
  }
}

// Traces every loop of next_ into raw_, keeping the outer boundary.
void ContourExtractor::trace_outer_boundary(const cv::Rect& roi) {
  const int w = roi.width;
  const double ox = roi.x, oy = roi.y;
  // An edge's cell c = y w + x: y = floor((c + 0.5) / w), within 0.5 / w of an integer
  // either way, so the product with the rounded 1 / w (relative error 2^-52) truncates to
  // it exactly: no division per edge.
  const double inv_w = 1.0 / w;
  // Every loop, as if from its smallest edge id (as a scan of all edges would meet it):
  // traced from wherever set_ meets it first and turned to start at that id. The outer
  // boundary is the largest counter-clockwise loop (of equal ones, the one of smallest id
  // first). Tracing resets what it visits.
  raw_.clear();
  double best_area = 0.0;
  int best_id = -1;
  for (const int id_start : set_) {
    if (next_[static_cast<std::size_t>(id_start)] < 0) continue;
    loop_.clear();
    int id = id_start, min_id = id_start;
    std::size_t min_at = 0;
    bool closed = false;
    while (true) {
      const int nx = next_[static_cast<std::size_t>(id)];
      if (nx < 0) break;
      if (id < min_id) min_id = id, min_at = loop_.size();
      const int cell = id >> 1, cy = static_cast<int>((cell + 0.5) * inv_w);
      const double ex = ox + (cell - cy * w), ey = oy + cy;
      const double t = edge_t_[static_cast<std::size_t>(id)];
      loop_.push_back(id % 2 == 0 ? Vec2(ex + t, ey) : Vec2(ex, ey + t));
      next_[static_cast<std::size_t>(id)] = -1;
      id = nx;
      if (id == id_start) {
        closed = true;
        break;
      }
    }
    if (!closed || loop_.size() < 3) continue;
    std::rotate(loop_.begin(), loop_.begin() + static_cast<std::ptrdiff_t>(min_at), loop_.end());
    const double a = signed_area(loop_);
    if (a < best_area || (a == best_area && best_id >= 0 && min_id < best_id)) {
      best_area = a;
      best_id = min_id;
      raw_.swap(loop_);
    }
  }
}

}  // namespace vgrasp
