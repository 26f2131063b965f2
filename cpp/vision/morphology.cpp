#include "vision/morphology.h"

#include <algorithm>
#include <opencv2/core/hal/intrin.hpp>
#include <opencv2/imgproc.hpp>

#include "core/errors.h"

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define VGRASP_MORPH_AVX2 1
#include <immintrin.h>
#else
#define VGRASP_MORPH_AVX2 0
#endif

namespace vgrasp {

namespace {

#if VGRASP_MORPH_AVX2
// The majority filter's two loops 32 columns at a time (AVX2; the callers check the CPU and
// finish the last columns): col[x] += (a[x] != 0) - (b[x] != 0), b optional; and
// out[x] = 255 where col[x - r] + .. + col[x + r] > half (the sum below 256), else 0.
// Each returns the columns it did.
__attribute__((target("avx2"))) int majority_update_avx2(unsigned char* col, const unsigned char* a,
                                                         const unsigned char* b, int w) {
  const __m256i zero = _mm256_setzero_si256();
  int x = 0;
  for (; x + 32 <= w; x += 32) {
    // A zero byte compares to 0xFF (-1): col + 1 + that adds one for a non-zero byte.
    __m256i c = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(col + x));
    const __m256i za = _mm256_cmpeq_epi8(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(a + x)), zero);
    c = _mm256_add_epi8(_mm256_sub_epi8(c, _mm256_set1_epi8(-1)), za);
    if (b) {
      const __m256i zb = _mm256_cmpeq_epi8(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(b + x)), zero);
      c = _mm256_add_epi8(_mm256_sub_epi8(c, zb), _mm256_set1_epi8(-1));
    }
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(col + x), c);
  }
  return x;
}

__attribute__((target("avx2"))) int majority_row_avx2(const unsigned char* col, int r, int half, unsigned char* out,
                                                      int w) {
  const __m256i above = _mm256_set1_epi8(static_cast<char>(half + 1));
  int x = 0;
  for (; x + 32 <= w; x += 32) {
    __m256i acc = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(col + x - r));
    for (int j = -r + 1; j <= r; ++j)
      acc = _mm256_add_epi8(acc, _mm256_loadu_si256(reinterpret_cast<const __m256i*>(col + x + j)));
    // acc > half, unsigned: max(acc, half + 1) == acc
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + x), _mm256_cmpeq_epi8(_mm256_max_epu8(acc, above), acc));
  }
  return x;
}
#endif

template <bool Erode>
inline unsigned char pick(unsigned char a, unsigned char b) {
  return Erode ? std::min(a, b) : std::max(a, b);
}

// out[x] = pick(a[x], b[x], c[x]) for x in [0, n) (c may be null), 16 bytes at a time where OpenCV has SIMD.
template <bool Erode>
void pick_rows(const unsigned char* a, const unsigned char* b, const unsigned char* c, unsigned char* out, int n) {
  int x = 0;
#if CV_SIMD128
  auto block = [&](int i) {
    cv::v_uint8x16 v = cv::v_load(a + i), w = cv::v_load(b + i);
    v = Erode ? cv::v_min(v, w) : cv::v_max(v, w);
    if (c) {
      const cv::v_uint8x16 u = cv::v_load(c + i);
      v = Erode ? cv::v_min(v, u) : cv::v_max(v, u);
    }
    cv::v_store(out + i, v);
  };
  for (; x + 16 <= n; x += 16) block(x);
  // The tail as one more block ending at n: where it overlaps, it recomputes the same
  // values (also when out is a: min and max are idempotent).
  if (x < n && n >= 16) {
    block(n - 16);
    x = n;
  }
#endif
  for (; x < n; ++x) {
    unsigned char v = pick<Erode>(a[x], b[x]);
    if (c) v = pick<Erode>(v, c[x]);
    out[x] = v;
  }
}

template <bool Erode>
void run(const cv::Mat& pad, const std::vector<int>& half, int r, int width, int height, cv::Mat& rows_buf,
         cv::Mat& dst) {
  // rows_buf holds, for each distinct half-width h (increasing), the horizontal
  // max/min over [x - h, x + h] of every padded row, columns r .. r + width - 1.
  const int pw = pad.cols, ph = pad.rows;
  std::vector<int> widths;
  for (int h : half)
    if (h >= 0 && std::find(widths.begin(), widths.end(), h) == widths.end()) widths.push_back(h);
  std::sort(widths.begin(), widths.end());
  rows_buf.create(ph * static_cast<int>(widths.size()), pw, CV_8UC1);
  std::vector<unsigned char> a(static_cast<std::size_t>(pw)), b(static_cast<std::size_t>(pw));
  for (int y = 0; y < ph; ++y) {
    const unsigned char* src = pad.ptr<unsigned char>(y);
    std::copy(src, src + pw, a.begin());
    int h = 0;
    for (std::size_t wi = 0; wi < widths.size(); ++wi) {
      for (; h < widths[wi]; ++h) {  // one pixel wider on each side (the ends are never read)
        const unsigned char* pa = a.data();
        unsigned char* pb = b.data();
        pick_rows<Erode>(pa, pa + 1, pa + 2, pb + 1, pw - 2);
        pb[0] = pa[0];
        pb[pw - 1] = pa[pw - 1];
        a.swap(b);
      }
      std::copy(a.begin(), a.end(), rows_buf.ptr<unsigned char>(static_cast<int>(wi) * ph + y));
    }
  }
  dst.create(height, width, CV_8UC1);
  const int k = static_cast<int>(half.size());
  std::vector<int> width_index(half.size(), -1);  // each kernel row's entry in widths
  for (int i = 0; i < k; ++i)
    if (half[static_cast<std::size_t>(i)] >= 0)
      width_index[static_cast<std::size_t>(i)] =
          static_cast<int>(std::find(widths.begin(), widths.end(), half[static_cast<std::size_t>(i)]) - widths.begin());
  for (int y = 0; y < height; ++y) {
    unsigned char* out = dst.ptr<unsigned char>(y);
    bool first = true;
    for (int i = 0; i < k; ++i) {
      if (half[static_cast<std::size_t>(i)] < 0) continue;
      const int wi = width_index[static_cast<std::size_t>(i)];
      const unsigned char* src = rows_buf.ptr<unsigned char>(wi * ph + y + i) + r;
      if (first) {
        std::copy(src, src + width, out);
        first = false;
      } else {
        pick_rows<Erode>(out, src, nullptr, out, width);
      }
    }
  }
}

}  // namespace

void EllipseMorphology::apply(const cv::Mat& parent, const cv::Rect& roi, int k, bool erode, cv::Mat& dst) {
  if (parent.type() != CV_8UC1 || k < 1 || k % 2 == 0 || (roi & cv::Rect(0, 0, parent.cols, parent.rows)) != roi ||
      roi.empty())
    throw InputError("morphology: expected an 8-bit image, an odd kernel size and a region inside the image");
  const int r = k / 2;
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(k, k));
  half_.assign(static_cast<std::size_t>(k), -1);
  bool runs = true;  // every row one run centred on the middle column
  for (int i = 0; i < k && runs; ++i) {
    const unsigned char* kr = kernel.ptr<unsigned char>(i);
    int j1 = -1, j2 = -1;
    for (int j = 0; j < k; ++j)
      if (kr[j]) {
        if (j1 < 0)
          j1 = j;
        else if (j2 != j - 1)
          runs = false;
        j2 = j;
      }
    if (j1 < 0) continue;
    if (j1 + j2 != 2 * r) runs = false;
    half_[static_cast<std::size_t>(i)] = r - j1;
  }
  if (!runs) {  // not a row-wise centred shape: OpenCV's filter
    if (erode)
      cv::erode(parent(roi), dst, kernel);
    else
      cv::dilate(parent(roi), dst, kernel);
    return;
  }
  // The padded source: parent pixels where they exist, the neutral value outside the parent.
  const unsigned char neutral = erode ? 255 : 0;
  pad_.create(roi.height + 2 * r, roi.width + 2 * r, CV_8UC1);
  pad_.setTo(neutral);
  const cv::Rect want(roi.x - r, roi.y - r, roi.width + 2 * r, roi.height + 2 * r);
  const cv::Rect have = want & cv::Rect(0, 0, parent.cols, parent.rows);
  parent(have).copyTo(pad_(have - want.tl()));
  if (erode)
    run<true>(pad_, half_, r, roi.width, roi.height, rows_, dst);
  else
    run<false>(pad_, half_, r, roi.width, roi.height, rows_, dst);
}

void chamfer_distance(const cv::Mat& sources, cv::Mat& dist, std::vector<std::int32_t>& scratch) {
  if (sources.type() != CV_8UC1 || sources.empty())
    throw InputError("chamfer_distance: expected a non-empty 8-bit image");
  // The weights of OpenCV's DIST_L2 3 x 3 mask in its fixed point (round(0.955 * 2^16), round(1.3693 * 2^16)).
  constexpr std::int32_t kStraight = 62587, kDiagonal = 89738;
  const int w = sources.cols, h = sources.rows;
  // Rows -1 .. h and columns -1 .. w: the frame outside the image is far from everything.
  const std::size_t pw = static_cast<std::size_t>(w) + 2;
  scratch.assign((static_cast<std::size_t>(h) + 2) * pw, kChamferFar);
  std::int32_t* base = scratch.data();
  auto row = [&](int y) { return base + static_cast<std::size_t>(y + 1) * pw + 1; };
  for (int y = 0; y < h; ++y) {  // down: from the row above, then from the left
    const std::int32_t* up = row(y - 1);
    std::int32_t* t = row(y);
    const unsigned char* s = sources.ptr<unsigned char>(y);
    for (int x = 0; x < w; ++x) {
      const std::int32_t v =
          std::min(std::min(up[x] + kStraight, std::min(up[x - 1], up[x + 1]) + kDiagonal), kChamferFar);
      t[x] = s[x] ? 0 : v;
    }
    std::int32_t run = t[0];
    for (int x = 1; x < w; ++x) t[x] = run = std::min(t[x], run + kStraight);
  }
  for (int y = h - 1; y >= 0; --y) {  // up: from the row below, then from the right
    const std::int32_t* down = row(y + 1);
    std::int32_t* t = row(y);
    for (int x = 0; x < w; ++x) {
      const std::int32_t v =
          std::min(std::min(down[x] + kStraight, std::min(down[x - 1], down[x + 1]) + kDiagonal), kChamferFar);
      t[x] = std::min(t[x], v);
    }
    std::int32_t run = t[w - 1];
    for (int x = w - 2; x >= 0; --x) t[x] = run = std::min(t[x], run + kStraight);
  }
  dist = cv::Mat(h, w, CV_32SC1, row(0), pw * sizeof(std::int32_t));
}

void majority_filter(const cv::Mat& src, cv::Mat& dst, int k, std::vector<unsigned char>& scratch) {
  if (src.type() != CV_8UC1 || src.empty() || k < 1 || k % 2 == 0 || k > 31)
    throw InputError("majority_filter: expected a non-empty 8-bit mask and an odd window of 1..31 px");
  const int w = src.cols, h = src.rows, r = k / 2, half = k * k / 2;
  dst.create(h, w, CV_8UC1);
#if VGRASP_MORPH_AVX2
  static const bool avx2 = __builtin_cpu_supports("avx2");
#endif
  // col[r + x]: how many of the rows y - r .. y + r (replicated) are non-zero at column x;
  // the r entries each side replicate the first and last column.
  scratch.assign(static_cast<std::size_t>(w + 2 * r), 0);
  unsigned char* col = scratch.data() + r;
  // col += (row y_add non-zero) - (row y_sub non-zero), rows replicated; y_sub < -r for none.
  auto update = [&](int y_add, int y_sub) {
    const unsigned char* a = src.ptr<unsigned char>(std::clamp(y_add, 0, h - 1));
    const unsigned char* b = y_sub >= -r ? src.ptr<unsigned char>(std::clamp(y_sub, 0, h - 1)) : nullptr;
    int x = 0;
#if VGRASP_MORPH_AVX2
    if (avx2) x = majority_update_avx2(col, a, b, w);
#endif
#if CV_SIMD128
    const cv::v_uint8x16 zero = cv::v_setzero_u8();
    for (; x + 16 <= w; x += 16) {  // a non-zero byte compares to 0xFF: subtracting it adds one
      cv::v_uint8x16 c = cv::v_sub_wrap(cv::v_load(col + x), cv::v_load(a + x) != zero);
      if (b) c = cv::v_add_wrap(c, cv::v_load(b + x) != zero);
      cv::v_store(col + x, c);
    }
#endif
    for (; x < w; ++x) col[x] = static_cast<unsigned char>(col[x] + (a[x] != 0) - (b && b[x] != 0));
  };
  for (int i = -r; i <= r; ++i) update(i, -r - 1);
  for (int y = 0; y < h; ++y) {
    for (int i = 1; i <= r; ++i) {
      col[-i] = col[0];
      col[w - 1 + i] = col[w - 1];
    }
    unsigned char* out = dst.ptr<unsigned char>(y);
    int x = 0;
    if (k <= 15) {  // the window's count fits a byte: k shifted column counts added, 16 or 32 columns at a time
#if VGRASP_MORPH_AVX2
      if (avx2) x = majority_row_avx2(col, r, half, out, w);
#endif
#if CV_SIMD128
      const cv::v_uint8x16 limit = cv::v_setall_u8(static_cast<unsigned char>(half));
      for (; x + 16 <= w; x += 16) {
        cv::v_uint8x16 acc = cv::v_load(col + x - r);
        for (int j = -r + 1; j <= r; ++j) acc = cv::v_add_wrap(acc, cv::v_load(col + x + j));
        cv::v_store(out + x, acc > limit);
      }
#endif
      for (; x < w; ++x) {
        int sum = 0;
        for (int j = -r; j <= r; ++j) sum += col[x + j];
        out[x] = sum > half ? 255 : 0;
      }
    } else {  // a running sum
      int sum = 0;
      for (int j = -r; j <= r; ++j) sum += col[j];
      for (; x < w; ++x) {
        out[x] = sum > half ? 255 : 0;
        if (x + 1 < w) sum += col[x + r + 1] - col[x - r];
      }
    }
    if (y + 1 < h) update(y + r + 1, y - r);
  }
}

}  // namespace vgrasp
