#include "vision/pipeline.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <sstream>

#include "core/errors.h"

namespace vgrasp {

namespace {

// floor((s + n / 2) / n) for a block of n <= 257^2 pixels (s <= 255 n) without a division
// (which would be most of the cost): x m / 2^41 with m = ceil(2^41 / n) = (2^41 + e) / n,
// e < n, exceeds x / n by x e / (n 2^41) < 1 / n, since x n <= 255.5 n^2 < 2^41; and
// x / n is at least 1 / n below the next integer, so the floor is exact.
struct RoundedMean {
  explicit RoundedMean(std::uint32_t n) : half(n / 2), mul(((std::uint64_t{1} << 41) + n - 1) / n) {}
  unsigned char operator()(std::uint32_t s) const { return static_cast<unsigned char>(((s + half) * mul) >> 41); }
  std::uint64_t half;
  std::uint64_t mul;
};

// Block means through 16-bit column sums: for each row of blocks, the f rows are summed
// into acc (one entry per column; f * 255 fits 16 bits for f <= 257), then f columns per
// block; rounded half up. F = f known at compile time for the common factors (the loops
// over a block's rows and columns unrolled), F = 0 for any other f.
template <int F>
void block_mean_rows(const cv::Mat& grey, int f_any, cv::Mat& out, std::uint16_t* acc) {
  const int f = F > 0 ? F : f_any;
  const int W = grey.cols, H = grey.rows;
  const int w = out.cols, h = out.rows;
  const int w_full = W / f;  // blocks f columns wide
  for (int by = 0; by < h; ++by) {
    const int y0 = by * f, y1 = std::min(H, y0 + f);
    if (F > 0 && y1 - y0 == F) {  // a whole row of blocks: all F rows in one pass
      const unsigned char* g[F > 0 ? F : 1];
      for (int i = 0; i < F; ++i) g[i] = grey.ptr<unsigned char>(y0 + i);
      for (int x = 0; x < W; ++x) {
        unsigned s = 0;
        for (int i = 0; i < F; ++i) s += g[i][x];
        acc[x] = static_cast<std::uint16_t>(s);
      }
    } else {
      const unsigned char* g0 = grey.ptr<unsigned char>(y0);
      for (int x = 0; x < W; ++x) acc[x] = g0[x];
      for (int y = y0 + 1; y < y1; ++y) {
        const unsigned char* g = grey.ptr<unsigned char>(y);
        for (int x = 0; x < W; ++x) acc[x] = static_cast<std::uint16_t>(acc[x] + g[x]);
      }
    }
    unsigned char* o = out.ptr<unsigned char>(by);
    const std::uint32_t rows = static_cast<std::uint32_t>(y1 - y0);
    const RoundedMean mean(rows * static_cast<std::uint32_t>(f));
    const std::uint16_t* a = acc;
    for (int bx = 0; bx < w_full; ++bx, a += f) {
      std::uint32_t s = 0;
      for (int i = 0; i < f; ++i) s += a[i];
      o[bx] = mean(s);
    }
    if (w_full < w) {  // the last, narrower block
      std::uint32_t s = 0;
      for (int x = w_full * f; x < W; ++x) s += acc[x];
      o[w_full] = RoundedMean(rows * static_cast<std::uint32_t>(W - w_full * f))(s);
    }
  }
}

// The same block by block in 64 bits, for factors beyond 16-bit column sums (images
// tens of thousands of pixels on a side only).
void block_mean_direct(const cv::Mat& grey, int f, cv::Mat& out) {
  for (int by = 0; by < out.rows; ++by)
    for (int bx = 0; bx < out.cols; ++bx) {
      const int y1 = std::min(grey.rows, by * f + f), x1 = std::min(grey.cols, bx * f + f);
      std::uint64_t s = 0;
      for (int y = by * f; y < y1; ++y) {
        const unsigned char* g = grey.ptr<unsigned char>(y);
        for (int x = bx * f; x < x1; ++x) s += g[x];
      }
      const std::uint64_t n = static_cast<std::uint64_t>(y1 - by * f) * static_cast<std::uint64_t>(x1 - bx * f);
      out.at<unsigned char>(by, bx) = static_cast<unsigned char>((s + n / 2) / n);
    }
}

// Bilinear grey at (x, y); Clamp: coordinates clamped to the image, else they must lie
// within [0, cols - 1] x [0, rows - 1].
template <bool Clamp>
inline float bilinear(const cv::Mat& g, float x, float y) {
  if (Clamp) {
    x = std::clamp(x, 0.f, static_cast<float>(g.cols - 1));
    y = std::clamp(y, 0.f, static_cast<float>(g.rows - 1));
  }
  const int x0 = std::min(static_cast<int>(x), std::max(g.cols - 2, 0));
  const int y0 = std::min(static_cast<int>(y), std::max(g.rows - 2, 0));
  const int x1 = std::min(x0 + 1, g.cols - 1), y1 = std::min(y0 + 1, g.rows - 1);
  const float fx = x - static_cast<float>(x0), fy = y - static_cast<float>(y0);
  const unsigned char* r0 = g.ptr<unsigned char>(y0);
  const unsigned char* r1 = g.ptr<unsigned char>(y1);
  const float top = r0[x0] + fx * (static_cast<float>(r0[x1]) - r0[x0]);
  const float bot = r1[x0] + fx * (static_cast<float>(r1[x1]) - r1[x0]);
  return top + fy * (bot - top);
}

// Signed grey along the line p + t n at t = t0 + step j, j = 0 .. count - 1: the mean of
// `lines` parallel lines one pixel apart (1 or 3) minus `level`, times `sign` (> 0 on the
// object's side).
void profile(const cv::Mat& g, const Vec2& p, const Vec2& n, double t0, double step, int count, int lines, float level,
             float sign, float* out) {
  const Vec2 a = p + t0 * n, b = p + (t0 + step * (count - 1)) * n;
  const double m = lines > 1 ? 1.0 : 0.0;
  const Vec2 tg(-n.y() * m, n.x() * m);
  const double lo_x = std::min(a.x(), b.x()) - std::abs(tg.x()), hi_x = std::max(a.x(), b.x()) + std::abs(tg.x());
  const double lo_y = std::min(a.y(), b.y()) - std::abs(tg.y()), hi_y = std::max(a.y(), b.y()) + std::abs(tg.y());
  const bool inside = lo_x >= 0 && lo_y >= 0 && hi_x <= g.cols - 1 && hi_y <= g.rows - 1;
  const float w = sign / static_cast<float>(lines);
  for (int j = 0; j < count; ++j) {
    const Vec2 q = a + (step * j) * n;
    const float x = static_cast<float>(q.x()), y = static_cast<float>(q.y());
    float v;
    if (lines == 1) {
      v = inside ? bilinear<false>(g, x, y) : bilinear<true>(g, x, y);
    } else {
      const float ux = static_cast<float>(tg.x()), uy = static_cast<float>(tg.y());
      v = inside ? bilinear<false>(g, x - ux, y - uy) + bilinear<false>(g, x, y) + bilinear<false>(g, x + ux, y + uy)
                 : bilinear<true>(g, x - ux, y - uy) + bilinear<true>(g, x, y) + bilinear<true>(g, x + ux, y + uy);
    }
    out[j] = w * v - sign * level;
  }
}

// The crossing from > 0 to <= 0 (object to background, along n) of the smoothed profile
// d(j) nearest t_ref, as t = t0 + step (j + fraction); false if there is none.
template <typename D>
bool nearest_crossing(const D& d, int count, double t0, double step, double t_ref, double& t_out) {
  bool found = false;
  float dj = d(0);
  for (int j = 0; j + 1 < count; ++j) {
    const float dn = d(j + 1);
    if (dj > 0.f && dn <= 0.f) {
      const double t = t0 + step * (j + static_cast<double>(dj) / (static_cast<double>(dj) - dn));
      if (!found || std::abs(t - t_ref) < std::abs(t_out - t_ref)) t_out = t;
      found = true;
    }
    dj = dn;
  }
  return found;
}

}  // namespace

void block_mean(const cv::Mat& grey, int f, cv::Mat& out, std::vector<std::uint16_t>& scratch) {
  if (grey.empty() || grey.type() != CV_8UC1 || f < 1)
    throw InputError("block_mean: expected an 8-bit grey image and f >= 1");
  if (f == 1) {
    grey.copyTo(out);
    return;
  }
  out.create((grey.rows + f - 1) / f, (grey.cols + f - 1) / f, CV_8UC1);
  if (f <= 257) {
    scratch.resize(static_cast<std::size_t>(grey.cols));
    using Rows = void (*)(const cv::Mat&, int, cv::Mat&, std::uint16_t*);
    static constexpr Rows kRows[] = {block_mean_rows<0>, block_mean_rows<0>, block_mean_rows<2>,
                                     block_mean_rows<3>, block_mean_rows<4>, block_mean_rows<5>,
                                     block_mean_rows<6>, block_mean_rows<7>, block_mean_rows<8>};
    (f < static_cast<int>(std::size(kRows)) ? kRows[f] : block_mean_rows<0>)(grey, f, out, scratch.data());
  } else {
    block_mean_direct(grey, f, out);
  }
}

int reduction_factor(int width, int height, int working_size_px) {
  const int side = std::max(width, height);
  if (working_size_px <= 0 || side <= working_size_px) return 1;
  // Rounded down: the level is never coarser than working_size_px (an 800 x 600 camera is
  // segmented as it is, not at 400 x 300).
  return std::max(1, side / working_size_px);
}

VisionPipeline::VisionPipeline(const VisionConfig& cfg) : cfg_(cfg), segmenter_(cfg), extractor_(cfg) {}

Contour VisionPipeline::analyse(const cv::Mat& grey, const Vec2& seed) {
  if (grey.empty() || grey.type() != CV_8UC1) throw InputError("segment: expected a non-empty 8-bit grey image");
  factor_ = reduction_factor(grey.cols, grey.rows, cfg_.working_size_px);
  refined_.clear();
  if (factor_ == 1) {
    seg_ = segmenter_.segment(grey, seed);
    return extractor_.extract(grey, seg_);
  }
  const int f = factor_;
  const double fd = f, half = 0.5 * (fd - 1.0);  // level pixel i covers image pixels f i .. f i + f - 1
  // The seed is checked against the image as Segmenter::segment checks it, so that the
  // messages speak of the image the caller gave.
  if (!std::isfinite(seed.x()) || !std::isfinite(seed.y())) throw InputError("seed: expected finite coordinates");
  const long sx = std::lround(seed.x()), sy = std::lround(seed.y());
  if (sx < 0 || sy < 0 || sx >= grey.cols || sy >= grey.rows) {
    std::ostringstream os;
    os << "seed (" << seed.x() << ", " << seed.y() << ") lies outside the " << grey.cols << "x" << grey.rows
       << " image";
    throw InputError(os.str());
  }
  block_mean(grey, f, reduced_, scratch_);
  const Vec2 seed_r = (seed - Vec2(half, half)) / fd;
  const Segmentation* lseg = nullptr;
  Contour c;
  try {
    lseg = &segmenter_.segment(reduced_, seed_r);
    c = extractor_.extract(reduced_, *lseg);
  } catch (const InputError& e) {
    std::ostringstream os;
    os << e.what() << " (on the " << reduced_.cols << "x" << reduced_.rows << " working level: the " << grey.cols << "x"
       << grey.rows << " image reduced " << f << "x, vision.working_size_px = " << cfg_.working_size_px << ")";
    throw InputError(os.str());
  }
  const Segmentation& s = *lseg;
  seg_ = s;
  seg_.centroid = fd * s.centroid + Vec2(half, half);
  seg_.area_px = s.area_px * f * f;
  seg_.bbox =
      cv::Rect(s.bbox.x * f, s.bbox.y * f, s.bbox.width * f, s.bbox.height * f) & cv::Rect(0, 0, grey.cols, grey.rows);

  // Refinement at full resolution, along each sample's normal: first the crossing of the
  // level nearest the sample on a coarse profile (the centre line every pixel, smoothed
  // 1 2 1) within reach of the level's rounding of corners and tips (3 level pixels each
  // way), then the crossing nearest that on a fine profile around it (the mean of three
  // lines one pixel apart across the normal, every half pixel, smoothed 1 4 6 4 1). A
  // sample without a crossing keeps the level's position.
  const double fg = extractor_.object_grey(), bg = extractor_.background_grey();
  const float level = static_cast<float>(0.5 * (fg + bg));
  const float sgn = fg > bg ? 1.f : -1.f;
  const int R = 3 * f;                     // coarse reach, px each way
  const int nc = 2 * R + 3;                // coarse samples at t = -R - 1 .. R + 1
  constexpr int kFine = 4;                 // fine reach, half pixels each way
  constexpr int nf = 2 * (kFine + 2) + 1;  // fine samples, with two each side for the kernel
  profile_.resize(static_cast<std::size_t>(nc + nf));
  float* pc = profile_.data();
  float* pf = pc + nc;
  refined_.resize(c.size());
  for (std::size_t k = 0; k < c.size(); ++k) {
    const Vec2 p = fd * c.points()[k] + Vec2(half, half);
    const Vec2& n = c.normals()[k];
    profile(grey, p, n, -R - 1.0, 1.0, nc, 1, level, sgn, pc);
    auto dc = [&](int j) { return 0.25f * (pc[j] + 2.f * pc[j + 1] + pc[j + 2]); };  // at t = j - R
    double tc = 0.0;
    if (!nearest_crossing(dc, nc - 2, -R, 1.0, 0.0, tc)) {
      refined_[k] = p;
      continue;
    }
    const double t0 = tc - 0.5 * (kFine + 2);
    profile(grey, p, n, t0, 0.5, nf, 3, level, sgn, pf);
    auto dfn = [&](int j) {  // at t = t0 + 0.5 (j + 2)
      const float* v = pf + j;
      return (v[0] + 4.f * v[1] + 6.f * v[2] + 4.f * v[3] + v[4]) / 16.f;
    };
    double tf = tc;
    nearest_crossing(dfn, nf - 4, t0 + 1.0, 0.5, tc, tf);
    refined_[k] = p + tf * n;
  }
  return Contour::from_outline(refined_, seg_.centroid, fd * cfg_.sample_spacing_px, fd * cfg_.normal_width_px);
}

}  // namespace vgrasp
