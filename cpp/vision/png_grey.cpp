#include "vision/png_grey.h"

#include <emmintrin.h>  // SSE2: part of every x86-64 processor
#include <libdeflate.h>

#include <cstdint>
#include <cstring>
#include <memory>
#include <type_traits>
#include <vector>

namespace vgrasp {

namespace {

std::uint32_t be32(const unsigned char* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) | std::uint32_t{p[3]};
}

bool is_type(const unsigned char* t, const char* name) { return std::memcmp(t, name, 4) == 0; }

// Ancillary chunks that libpng reads without changing the pixels OpenCV asks it for. A
// malformed one is a warning to libpng, never an error, so OpenCV decodes the file all the
// same. `before_idat`: only where the standard puts them (libpng's "out of place" is benign
// too, but staying with what is certain costs nothing). eXIf is not here: OpenCV applies
// its orientation. PLTE is here only for colour images (a suggested palette).
bool harmless_chunk(const unsigned char* t, bool colour, bool before_idat) {
  static const char* const kAnywhere[] = {"tEXt", "zTXt", "iTXt", "tIME"};
  static const char* const kBeforeIdat[] = {"pHYs", "bKGD", "sBIT"};
  for (const char* name : kAnywhere)
    if (is_type(t, name)) return true;
  if (!before_idat) return false;
  for (const char* name : kBeforeIdat)
    if (is_type(t, name)) return true;
  return colour && is_type(t, "PLTE");
}

// Channels of a PNG colour type at a bit depth, or 0 for a combination the standard forbids.
int png_channels(int colour, int depth) {
  const bool d8_16 = depth == 8 || depth == 16, low = depth == 1 || depth == 2 || depth == 4 || depth == 8;
  switch (colour) {
    case 0:
      return low || depth == 16 ? 1 : 0;
    case 2:
      return d8_16 ? 3 : 0;
    case 3:
      return low ? 1 : 0;
    case 4:
      return d8_16 ? 2 : 0;
    case 6:
      return d8_16 ? 4 : 0;
    default:
      return 0;
  }
}

// libpng's default limits on the width and the height (PNG_USER_WIDTH_MAX, PNG_USER_HEIGHT_MAX).
constexpr std::uint32_t kLibpngMaxSide = 1000000u;
// Deflate writes at most 258 bytes per 2 bits of code (a 1-bit length and a 1-bit distance code).
constexpr double kMaxInflateRatio = 1032.0;

struct DecompressorDeleter {
  void operator()(libdeflate_decompressor* d) const { libdeflate_free_decompressor(d); }
};

// Working memory kept per thread: the decompressor and the inflated (filtered) rows.
struct Scratch {
  std::unique_ptr<libdeflate_decompressor, DecompressorDeleter> inflater{libdeflate_alloc_decompressor()};
  std::vector<unsigned char> idat, raw, zero;
};

Scratch& scratch() {
  thread_local Scratch s;
  return s;
}

// The Sub (1), Average (3) and Paeth (4) filters of one row of B-byte pixels (B <= 4): a
// pixel's bytes are the 16-bit lanes of one SSE2 register, so each pixel is a few register
// operations on the one before it, and Paeth's choice of predictor is made by masks, not
// branches (noise in an image makes a branching choice a coin toss for the predictor). The
// PNG rules: Sub adds the left pixel a, Average (a + b) / 2 with b the pixel above, Paeth a
// when pa = |p - a| is the smallest, else b when pb is, else c, the pixel above-left
// (p = a + b - c).
// A pixel's B bytes as 16-bit lanes. Read4 reads 4 bytes (for B = 3 one of the next pixel,
// whose lane is never stored): one load the CPU forwards from nothing, where assembling 3
// bytes would wait on a partial store each pixel. Only where 4 bytes remain in the row.
template <int B, bool Read4>
__m128i load_pixel(const unsigned char* p) {
  std::uint32_t v = 0;
  std::memcpy(&v, p, Read4 ? 4 : B);
  return _mm_unpacklo_epi8(_mm_cvtsi32_si128(static_cast<int>(v)), _mm_setzero_si128());
}

template <int B, int Filter>
void unfilter_pixels(unsigned char* row, const unsigned char* prev, std::size_t n) {
  auto abs16 = [](__m128i x) { return _mm_max_epi16(x, _mm_sub_epi16(_mm_setzero_si128(), x)); };
  auto select = [](__m128i mask, __m128i yes, __m128i no) {
    return _mm_or_si128(_mm_and_si128(mask, yes), _mm_andnot_si128(mask, no));
  };
  __m128i a = _mm_setzero_si128(), c = _mm_setzero_si128();  // left and up-left, unfiltered
  auto pixel = [&](std::size_t i, auto read4) {
    constexpr bool kRead4 = decltype(read4)::value;
    __m128i pred;
    if constexpr (Filter == 1) {
      pred = a;
    } else {
      const __m128i b = load_pixel<B, kRead4>(prev + i);
      if constexpr (Filter == 3) {
        pred = _mm_srli_epi16(_mm_add_epi16(a, b), 1);
      } else {
        const __m128i b_c = _mm_sub_epi16(b, c), a_c = _mm_sub_epi16(a, c);
        const __m128i pa = abs16(b_c), pb = abs16(a_c), pc = abs16(_mm_add_epi16(b_c, a_c));
        const __m128i least = _mm_min_epi16(_mm_min_epi16(pa, pb), pc);
        pred = select(_mm_cmpeq_epi16(least, pa), a, select(_mm_cmpeq_epi16(least, pb), b, c));
      }
      c = b;
    }
    a = _mm_and_si128(_mm_add_epi16(load_pixel<B, kRead4>(row + i), pred), _mm_set1_epi16(0xff));
    const std::uint32_t out = static_cast<std::uint32_t>(_mm_cvtsi128_si32(_mm_packus_epi16(a, a)));
    std::memcpy(row + i, &out, B);
  };
  std::size_t i = 0;
  for (; i + 4 <= n; i += B) pixel(i, std::true_type{});
  for (; i < n; i += B) pixel(i, std::false_type{});
}

template <int B>
void unfilter_pixels(unsigned char filter, unsigned char* row, const unsigned char* prev, std::size_t n) {
  if (filter == 1) unfilter_pixels<B, 1>(row, prev, n);
  if (filter == 3) unfilter_pixels<B, 3>(row, prev, n);
  if (filter == 4) unfilter_pixels<B, 4>(row, prev, n);
}

bool unfilter(unsigned char filter, unsigned char* row, const unsigned char* prev, std::size_t n, int bpp) {
  if (filter > 4) return false;
  if (filter == 0) return true;
  if (filter == 2) {
    for (std::size_t i = 0; i < n; ++i) row[i] = static_cast<unsigned char>(row[i] + prev[i]);
    return true;
  }
  switch (bpp) {  // n is a whole number of pixels
    case 1:
      unfilter_pixels<1>(filter, row, prev, n);
      break;
    case 2:
      unfilter_pixels<2>(filter, row, prev, n);
      break;
    case 3:
      unfilter_pixels<3>(filter, row, prev, n);
      break;
    default:
      unfilter_pixels<4>(filter, row, prev, n);
      break;
  }
  return true;
}

// libpng's rgb_to_gray without gamma tables, with the weights OpenCV sets (0.299, 0.587):
// 15-bit fixed-point coefficients truncated as libpng computes them, grey pixels copied.
constexpr std::uint32_t kRed = 29900u * 32768u / 100000u, kGreen = 58700u * 32768u / 100000u,
                        kBlue = 32768u - kRed - kGreen;

void row_to_grey(const unsigned char* src, unsigned char* dst, int width, int channels) {
  switch (channels) {
    case 1:
      std::memcpy(dst, src, static_cast<std::size_t>(width));
      break;
    case 2:
      for (int x = 0; x < width; ++x) dst[x] = src[2 * x];
      break;
    default:
      for (int x = 0; x < width; ++x, src += channels) {
        // Without a branch (in a noisy image "grey or not" is unpredictable): the weighted
        // sum, or r itself where r = g = b.
        const std::uint32_t r = src[0], g = src[1], b = src[2];
        const std::uint32_t y = (kRed * r + kGreen * g + kBlue * b) >> 15;
        const std::uint32_t grey = static_cast<std::uint32_t>((r == g) & (r == b));
        dst[x] = static_cast<unsigned char>(y + ((r - y) & (0u - grey)));
      }
  }
}

}  // namespace

PngGrey decode_png_grey(const unsigned char* data, std::size_t size, cv::Mat& out, double max_pixels, int* width_out,
                        int* height_out) {
  static const unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  if (size < 8 + 25 || std::memcmp(data, kSignature, 8) != 0) return PngGrey::kNotCovered;
  // The header, before anything else and for every PNG: the size it states, checked
  // against the limit and against what the file's bytes can inflate to.
  if (be32(data + 8) != 13 || !is_type(data + 12, "IHDR")) return PngGrey::kNotCovered;  // libpng refuses it too
  const unsigned char* ihdr = data + 16;
  const std::uint32_t w = be32(ihdr), h = be32(ihdr + 4);
  const int depth = ihdr[8], colour = ihdr[9];
  const int channels = png_channels(colour, depth);
  if (w == 0 || h == 0 || w > kLibpngMaxSide || h > kLibpngMaxSide || channels == 0) return PngGrey::kNotCovered;
  const int width = static_cast<int>(w), height = static_cast<int>(h);
  if (width_out) *width_out = width;
  if (height_out) *height_out = height;
  if (static_cast<double>(w) * static_cast<double>(h) > max_pixels) return PngGrey::kTooLarge;
  // The pixel data alone (without the filter bytes, interlaced or not) is at least this much.
  const double least_raw = static_cast<double>(w) * static_cast<double>(h) * channels * depth / 8.0;
  if (least_raw > kMaxInflateRatio * static_cast<double>(size) + 65536.0) return PngGrey::kCorrupt;
  if (depth != 8 || ihdr[10] != 0 || ihdr[11] != 0 || ihdr[12] != 0)
    return PngGrey::kNotCovered;                 // deflate, filter 0, no interlace
  if (colour == 3) return PngGrey::kNotCovered;  // palette
  Scratch& s = scratch();
  if (!s.inflater) return PngGrey::kNotCovered;
  std::size_t pos = 8;
  bool seen_end = false, idat_done = false;
  const unsigned char* single_idat = nullptr;
  std::size_t single_len = 0, n_idat = 0;
  s.idat.clear();
  while (pos + 12 <= size) {
    const std::uint32_t len = be32(data + pos);
    const unsigned char* type = data + pos + 4;
    if (len > size - pos - 12) return PngGrey::kNotCovered;
    const unsigned char* body = data + pos + 8;
    if (libdeflate_crc32(0, type, len + 4) != be32(body + len)) return PngGrey::kNotCovered;
    if (pos == 8) {
      // IHDR, read above
    } else if (is_type(type, "IDAT")) {
      if (idat_done) return PngGrey::kNotCovered;  // IDAT chunks must follow one another
      if (n_idat == 1) s.idat.assign(single_idat, single_idat + single_len);
      if (n_idat == 0) {
        single_idat = body;
        single_len = len;
      } else {
        s.idat.insert(s.idat.end(), body, body + len);
      }
      ++n_idat;
    } else if (is_type(type, "IEND")) {
      if (len != 0) return PngGrey::kNotCovered;
      seen_end = true;
      break;
    } else {
      if (n_idat > 0) idat_done = true;
      // A chunk that changes the grey levels (gAMA, sRGB, tRNS, ...), EXIF, an animation or an unknown one.
      if (!harmless_chunk(type, channels >= 3, n_idat == 0)) return PngGrey::kNotCovered;
    }
    pos += 12 + static_cast<std::size_t>(len);
  }
  if (!seen_end || n_idat == 0) return PngGrey::kNotCovered;
  const std::size_t row_bytes = static_cast<std::size_t>(width) * static_cast<std::size_t>(channels);
  const std::size_t stride = row_bytes + 1;
  const std::size_t raw_size = stride * static_cast<std::size_t>(height);
  const unsigned char* z = n_idat == 1 ? single_idat : s.idat.data();
  const std::size_t z_len = n_idat == 1 ? single_len : s.idat.size();
  if (static_cast<double>(raw_size) > kMaxInflateRatio * static_cast<double>(z_len) + 65536.0) return PngGrey::kCorrupt;
  s.raw.resize(raw_size);
  std::size_t got = 0;
  const bool inflated =
      libdeflate_zlib_decompress(s.inflater.get(), z, z_len, s.raw.data(), raw_size, &got) == LIBDEFLATE_SUCCESS &&
      got == raw_size;
  bool ok = inflated;
  if (ok) {
    s.zero.assign(row_bytes, 0);
    out.create(height, width, CV_8UC1);
    const unsigned char* prev = s.zero.data();
    for (int y = 0; y < height && ok; ++y) {
      unsigned char* line = s.raw.data() + stride * static_cast<std::size_t>(y);
      ok = unfilter(line[0], line + 1, prev, row_bytes, channels);
      if (ok) row_to_grey(line + 1, out.ptr<unsigned char>(y), width, channels);
      prev = line + 1;
    }
  }
  // Working memory is kept for the next image of a camera-sized stream, not for a huge one.
  constexpr std::size_t kKeepBytes = std::size_t{64} << 20;
  if (s.raw.capacity() > kKeepBytes) std::vector<unsigned char>().swap(s.raw);
  if (s.idat.capacity() > kKeepBytes) std::vector<unsigned char>().swap(s.idat);
  if (!ok) out.release();
  // A stream that does not inflate, or a bad filter byte: OpenCV's libpng decides (it may warn and read on).
  return ok ? PngGrey::kDecoded : PngGrey::kNotCovered;
}

}  // namespace vgrasp
