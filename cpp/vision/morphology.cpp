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

}  // namespace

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
