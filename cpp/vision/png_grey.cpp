#include "vision/png_grey.h"

#include <emmintrin.h>  // SSE2: part of every x86-64 processor
#include <isa-l/igzip_lib.h>
#include <libdeflate.h>
#include <tmmintrin.h>  // SSSE3: only in functions for it, used where the processor has it

#include <cstdint>
#include <cstring>
#include <memory>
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

// Bytes that the filters and the grey conversion may read past a row's end (and the filters
// write), being whole registers: the grey conversion's last group of 16 pixels reads at
// most 16 * 4 - 4 bytes past the row. The work buffers have this much more, zeroed.
constexpr std::size_t kSlack = 64;

// Working memory kept per thread: ISA-L's inflate state (87 KB, so on the heap), the
// concatenated IDAT data, the inflated (filtered) rows, and three unfiltered rows: zeros
// (the row above the first) and two that the rows take in turn.
struct Scratch {
  std::unique_ptr<inflate_state> inflater{new inflate_state};
  std::vector<unsigned char> idat, raw, rows;
};

Scratch& scratch() {
  thread_local Scratch s;
  return s;
}

// A zlib stream (RFC 1950) inflated into exactly `out_size` bytes at `out`: ISA-L's
// one-call inflate of the deflate data, which takes a third less time than libdeflate
// 1.14's on a camera image as OpenCV writes it (level 1, run-length matches only, so
// nearly all literals). The 2-byte header is checked as libdeflate and libpng check it:
// deflate, a window of at most 32 KB, the check bits, no preset dictionary. The Adler-32
// after the deflate data is checked here, with libdeflate's (twice as fast as ISA-L's).
// Bytes after it are ignored, as libpng and libdeflate ignore them.
// One difference from zlib (libpng's inflate) remains: ISA-L takes a Huffman code that
// leaves codewords unused (an incomplete code) and fails only if the data use one, where
// zlib refuses the block. zlib, libdeflate and libpng write complete codes (but for a lone
// distance code, which zlib takes too), so only a made-up file, with right CRCs and
// Adler-32, is decoded here where OpenCV refuses it.
bool inflate_zlib(inflate_state& st, const unsigned char* z, std::size_t z_len, unsigned char* out,
                  std::size_t out_size) {
  if (z_len < 2 + 4 || z_len > UINT32_MAX || out_size > UINT32_MAX) return false;
  const unsigned cmf = z[0], flg = z[1];
  if ((cmf & 0x0F) != 8 || (cmf >> 4) > 7 || (cmf * 256 + flg) % 31 != 0 || (flg & 0x20) != 0) return false;
  isal_inflate_init(&st);
  st.crc_flag = ISAL_DEFLATE;                      // raw deflate: the checksum is ours
  st.next_in = const_cast<unsigned char*>(z + 2);  // ISA-L only reads it
  st.avail_in = static_cast<std::uint32_t>(z_len - 2);
  st.next_out = out;
  st.avail_out = static_cast<std::uint32_t>(out_size);
  if (isal_inflate_stateless(&st) != ISAL_DECOMP_OK || st.block_state != ISAL_BLOCK_FINISH || st.total_out != out_size)
    return false;
  // On success next_in is the first byte after the deflate data's last (whole or part) byte.
  return st.avail_in >= 4 && be32(st.next_in) == libdeflate_adler32(1, out, out_size);
}

// The PNG filters undone for one row: `src` its n filtered bytes, `prev` the row above
// unfiltered, `dst` where this row goes unfiltered (never `src`: a row's 16-byte stores
// would overwrite bytes it has not read yet). Every pointer may be read and `dst` written
// up to 16 bytes past n (within kSlack). The rules, with a the byte one pixel to the left,
// b the one above and c above-left (0 outside the image): Sub adds a, Up b, Average
// (a + b) / 2, Paeth a when pa = |p - a| is the smallest, else b when pb is, else c
// (p = a + b - c).

// Each pixel of a register of B-byte pixels (16 / B whole ones: 16, 16, 15 or 16 bytes)
// plus all those before it in the register, bytewise, in shifted additions that double
// the reach each time (4, 3, 3 and 2 of them).
template <int B, int Shift = B>
__m128i prefix_sum(__m128i x) {
  if constexpr (Shift < 16 / B * B) {
    return prefix_sum<B, 2 * Shift>(_mm_add_epi8(x, _mm_slli_si128(x, Shift)));
  } else {
    return x;
  }
}

// Sub: a running sum along the row, one register of pixels at a time. Within a register it
// is prefix_sum; the register's last pixel, copied into every pixel slot, carries the sum
// to the next. That carry is the previous carry plus the copies of this register's last
// prefix-summed pixel, so the chain from register to register is one addition; the rest
// overlaps.
template <int B>
void unfilter_sub(const unsigned char* src, unsigned char* dst, std::size_t n) {
  constexpr int kBytes = 16 / B * B;  // whole pixels in a register (the 16th byte for B = 3 is not one)
  __m128i carry = _mm_setzero_si128();
  for (std::size_t i = 0; i < n; i += kBytes) {
    const __m128i x = prefix_sum<B>(_mm_loadu_si128(reinterpret_cast<const __m128i*>(src + i)));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(dst + i), _mm_add_epi8(x, carry));
    // The last pixel alone in the first slot (the bytes above kBytes shifted out), then in every slot.
    const __m128i last = _mm_srli_si128(_mm_slli_si128(x, 16 - kBytes), 16 - B);
    carry = _mm_add_epi8(carry, prefix_sum<B>(last));
  }
}

// Whether the processor has SSSE3 (pshufb: any byte of a register to any place; since 2006
// in Intel's, 2011 in AMD's). The build targets plain x86-64, so the two functions for it
// below are compiled for SSSE3 on their own and chosen here, once.
bool has_ssse3() {
  static const bool yes = __builtin_cpu_supports("ssse3");
  return yes;
}

// Sub for 3-byte pixels with SSSE3: the carry is the row's last pixel so far, copied into
// every slot by one shuffle, which keeps the chain from register to register at two steps.
__attribute__((target("ssse3"))) void unfilter_sub3_ssse3(const unsigned char* src, unsigned char* dst, std::size_t n) {
  const __m128i spread_last = _mm_setr_epi8(12, 13, 14, 12, 13, 14, 12, 13, 14, 12, 13, 14, 12, 13, 14, 12);
  __m128i carry = _mm_setzero_si128();
  for (std::size_t i = 0; i < n; i += 15) {
    const __m128i x = prefix_sum<3>(_mm_loadu_si128(reinterpret_cast<const __m128i*>(src + i)));
    const __m128i row = _mm_add_epi8(x, carry);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(dst + i), row);
    carry = _mm_shuffle_epi8(row, spread_last);
  }
}

void unfilter_up(const unsigned char* src, const unsigned char* prev, unsigned char* dst, std::size_t n) {
  for (std::size_t i = 0; i < n; i += 16) {
    const __m128i x = _mm_loadu_si128(reinterpret_cast<const __m128i*>(src + i));
    const __m128i b = _mm_loadu_si128(reinterpret_cast<const __m128i*>(prev + i));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(dst + i), _mm_add_epi8(x, b));
  }
}

// Average and Paeth depend on the unfiltered pixel to the left through a division or a
// choice, so they go pixel by pixel, a pixel's bytes in the low lanes of one SSE2 register:
// 4 bytes loaded and stored (for B < 4 some of the next pixel, whose lanes only ever meet
// lanes of their own and which is written after).
__m128i load4(const unsigned char* p) {
  std::uint32_t v;
  std::memcpy(&v, p, 4);
  return _mm_cvtsi32_si128(static_cast<int>(v));
}

void store4(unsigned char* p, __m128i x) {
  const std::uint32_t v = static_cast<std::uint32_t>(_mm_cvtsi128_si32(x));
  std::memcpy(p, &v, 4);
}

// Average in bytes: pavgb rounds (a + b) / 2 up, and on complements that is rounding down:
// (a + b) / 2 = ~pavgb(~a, ~b). So the complement of the unfiltered pixel, ~(f + (a + b) / 2),
// is pavgb(~a, ~b) - f, and the chain from pixel to pixel is those two steps.
template <int B>
void unfilter_avg(const unsigned char* src, const unsigned char* prev, unsigned char* dst, std::size_t n) {
  const __m128i ones = _mm_set1_epi8(-1);
  __m128i not_a = ones;  // the complement of the pixel to the left (0 left of the first)
  for (std::size_t i = 0; i < n; i += B) {
    const __m128i not_b = _mm_xor_si128(load4(prev + i), ones);
    not_a = _mm_sub_epi8(_mm_avg_epu8(not_a, not_b), load4(src + i));
    store4(dst + i, _mm_xor_si128(not_a, ones));
  }
}

// Paeth in 16-bit lanes (p - a and the like need 9 bits), its predictor chosen by masks, not
// branches (noise in an image makes a branching choice a coin toss).
template <int B>
void unfilter_paeth(const unsigned char* src, const unsigned char* prev, unsigned char* dst, std::size_t n) {
  auto widen = [](__m128i x) { return _mm_unpacklo_epi8(x, _mm_setzero_si128()); };
  auto abs16 = [](__m128i x) { return _mm_max_epi16(x, _mm_sub_epi16(_mm_setzero_si128(), x)); };
  auto select = [](__m128i mask, __m128i yes, __m128i no) {
    return _mm_or_si128(_mm_and_si128(mask, yes), _mm_andnot_si128(mask, no));
  };
  __m128i a = _mm_setzero_si128(), c = _mm_setzero_si128();  // left and up-left, unfiltered
  for (std::size_t i = 0; i < n; i += B) {
    const __m128i b = widen(load4(prev + i));
    const __m128i b_c = _mm_sub_epi16(b, c), a_c = _mm_sub_epi16(a, c);
    const __m128i pa = abs16(b_c), pb = abs16(a_c), pc = abs16(_mm_add_epi16(b_c, a_c));
    const __m128i least = _mm_min_epi16(_mm_min_epi16(pa, pb), pc);
    const __m128i pred = select(_mm_cmpeq_epi16(least, pa), a, select(_mm_cmpeq_epi16(least, pb), b, c));
    c = b;
    a = _mm_and_si128(_mm_add_epi16(widen(load4(src + i)), pred), _mm_set1_epi16(0xff));
    store4(dst + i, _mm_packus_epi16(a, a));
  }
}

template <int B>
void unfilter_pixels(unsigned char filter, const unsigned char* src, const unsigned char* prev, unsigned char* dst,
                     std::size_t n) {
  if (filter == 1) {
    if (B == 3 && has_ssse3()) {
      unfilter_sub3_ssse3(src, dst, n);
    } else {
      unfilter_sub<B>(src, dst, n);
    }
  }
  if (filter == 3) unfilter_avg<B>(src, prev, dst, n);
  if (filter == 4) unfilter_paeth<B>(src, prev, dst, n);
}

// Filters 1 to 4 (None needs no work: its row is used where it is).
void unfilter(unsigned char filter, const unsigned char* src, const unsigned char* prev, unsigned char* dst,
              std::size_t n, int bpp) {
  if (filter == 2) {
    unfilter_up(src, prev, dst, n);
    return;
  }
  switch (bpp) {  // n is a whole number of pixels
    case 1:
      unfilter_pixels<1>(filter, src, prev, dst, n);
      break;
    case 2:
      unfilter_pixels<2>(filter, src, prev, dst, n);
      break;
    case 3:
      unfilter_pixels<3>(filter, src, prev, dst, n);
      break;
    default:
      unfilter_pixels<4>(filter, src, prev, dst, n);
      break;
  }
}

// libpng's rgb_to_gray without gamma tables, with the weights OpenCV sets (0.299, 0.587):
// 15-bit fixed-point coefficients truncated as libpng computes them, and the weighted sum
// truncated. libpng copies r where r = g = b; the weights add up to 32768, so the sum is
// then exactly r too, and no pixel needs that case.
constexpr std::uint32_t kRed = 29900u * 32768u / 100000u, kGreen = 58700u * 32768u / 100000u,
                        kBlue = 32768u - kRed - kGreen;
static_assert(kRed + kGreen + kBlue == 32768u, "a grey pixel's weighted sum is itself");

// Four pixels' weighted sums kRed r + kGreen g + kBlue b as 32-bit lanes, from two registers
// that hold them as 16-bit lanes r, g, b, x (x weighed 0): pmaddwd makes the pairs
// kRed r + kGreen g and kBlue b, which are then added pixel by pixel.
__m128i weigh4(__m128i px01, __m128i px23) {
  const __m128i w = _mm_setr_epi16(kRed, kGreen, kBlue, 0, kRed, kGreen, kBlue, 0);
  const __m128 s01 = _mm_castsi128_ps(_mm_madd_epi16(px01, w)), s23 = _mm_castsi128_ps(_mm_madd_epi16(px23, w));
  return _mm_add_epi32(_mm_castps_si128(_mm_shuffle_ps(s01, s23, _MM_SHUFFLE(2, 0, 2, 0))),
                       _mm_castps_si128(_mm_shuffle_ps(s01, s23, _MM_SHUFFLE(3, 1, 3, 1))));
}

// The weighted sums of the four pixels of C bytes (3 or 4) at p (16 bytes read).
template <int C>
__m128i weigh4_at(const unsigned char* p) {
  const __m128i zero = _mm_setzero_si128(), x = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p));
  if constexpr (C == 4) {
    return weigh4(_mm_unpacklo_epi8(x, zero), _mm_unpackhi_epi8(x, zero));
  } else {
    // Each pixel into a 32-bit lane of its own (its 4th byte is the next pixel's red).
    const __m128i p01 = _mm_unpacklo_epi32(x, _mm_srli_si128(x, 3));
    const __m128i p23 = _mm_unpacklo_epi32(_mm_srli_si128(x, 6), _mm_srli_si128(x, 9));
    return weigh4(_mm_unpacklo_epi8(p01, zero), _mm_unpacklo_epi8(p23, zero));
  }
}

// Sixteen grey pixels from 16 pixels of C channels (2, 3 or 4) at src: for grey + alpha the
// grey bytes, for colour the weighted sums. Reads 16 * C + 4 bytes at most.
template <int C>
__m128i grey16(const unsigned char* src) {
  if constexpr (C == 2) {
    const __m128i lo = _mm_set1_epi16(0xff);
    const __m128i a = _mm_loadu_si128(reinterpret_cast<const __m128i*>(src));
    const __m128i b = _mm_loadu_si128(reinterpret_cast<const __m128i*>(src + 16));
    return _mm_packus_epi16(_mm_and_si128(a, lo), _mm_and_si128(b, lo));
  } else {
    __m128i y[4];
    for (int k = 0; k < 4; ++k) y[k] = _mm_srli_epi32(weigh4_at<C>(src + 4 * C * k), 15);  // each at most 255
    return _mm_packus_epi16(_mm_packs_epi32(y[0], y[1]), _mm_packs_epi32(y[2], y[3]));
  }
}

// One unfiltered row of `width` pixels of C channels (readable up to kSlack past it) to grey.
template <int C>
void row_to_grey(const unsigned char* src, unsigned char* dst, int width) {
  int x = 0;
  for (; x + 16 <= width; x += 16)
    _mm_storeu_si128(reinterpret_cast<__m128i*>(dst + x), grey16<C>(src + static_cast<std::size_t>(C) * x));
  if (x < width) {  // the last few: through a buffer, so that nothing is written past the row
    alignas(16) unsigned char tail[16];
    _mm_store_si128(reinterpret_cast<__m128i*>(tail), grey16<C>(src + static_cast<std::size_t>(C) * x));
    std::memcpy(dst + x, tail, static_cast<std::size_t>(width - x));
  }
}

// RGB to grey with SSSE3: two shuffles set four pixels' r, g and b out as 16-bit lanes,
// pmaddwd weighs them, and one addition makes the sums (the same arithmetic as weigh4).
__attribute__((target("ssse3"))) void row_to_grey3_ssse3(const unsigned char* src, unsigned char* dst, int width) {
  const __m128i take_rg = _mm_setr_epi8(0, -1, 1, -1, 3, -1, 4, -1, 6, -1, 7, -1, 9, -1, 10, -1);
  const __m128i take_b = _mm_setr_epi8(2, -1, -1, -1, 5, -1, -1, -1, 8, -1, -1, -1, 11, -1, -1, -1);
  const __m128i w_rg = _mm_set1_epi32(static_cast<int>(kGreen << 16 | kRed)), w_b = _mm_set1_epi32(kBlue);
  alignas(16) unsigned char tail[16];
  for (int x = 0; x < width; x += 16) {
    __m128i y[4];
    for (int k = 0; k < 4; ++k) {
      const __m128i p =
          _mm_loadu_si128(reinterpret_cast<const __m128i*>(src + 3 * static_cast<std::size_t>(x) + 12 * k));
      const __m128i sum = _mm_add_epi32(_mm_madd_epi16(_mm_shuffle_epi8(p, take_rg), w_rg),
                                        _mm_madd_epi16(_mm_shuffle_epi8(p, take_b), w_b));
      y[k] = _mm_srli_epi32(sum, 15);
    }
    const __m128i grey = _mm_packus_epi16(_mm_packs_epi32(y[0], y[1]), _mm_packs_epi32(y[2], y[3]));
    if (x + 16 <= width) {
      _mm_storeu_si128(reinterpret_cast<__m128i*>(dst + x), grey);
    } else {  // the last few: through a buffer, so that nothing is written past the row
      _mm_store_si128(reinterpret_cast<__m128i*>(tail), grey);
      std::memcpy(dst + x, tail, static_cast<std::size_t>(width - x));
    }
  }
}

void row_to_grey(const unsigned char* src, unsigned char* dst, int width, int channels) {
  switch (channels) {
    case 1:
      std::memcpy(dst, src, static_cast<std::size_t>(width));
      break;
    case 2:
      row_to_grey<2>(src, dst, width);
      break;
    case 3:
      if (has_ssse3()) {
        row_to_grey3_ssse3(src, dst, width);
      } else {
        row_to_grey<3>(src, dst, width);
      }
      break;
    default:
      row_to_grey<4>(src, dst, width);
      break;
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
  s.raw.resize(raw_size + kSlack);
  bool ok = inflate_zlib(*s.inflater, z, z_len, s.raw.data(), raw_size);
  if (ok) {
    std::memset(s.raw.data() + raw_size, 0, kSlack);  // read past the last row (ISA-L may have written there)
    // Zeros (the row above the first) and the two rows that the rows take in turn.
    const std::size_t row_span = row_bytes + kSlack;
    s.rows.assign(3 * row_span, 0);
    out.create(height, width, CV_8UC1);
    const unsigned char* prev = s.rows.data();
    for (int y = 0; y < height && ok; ++y) {
      const unsigned char* line = s.raw.data() + stride * static_cast<std::size_t>(y);
      const unsigned char filter = line[0];
      const unsigned char* row = line + 1;  // None: the row as it is
      if (filter > 4) {
        ok = false;
      } else if (filter != 0) {
        unsigned char* dst = s.rows.data() + row_span * static_cast<std::size_t>(1 + (y & 1));
        unfilter(filter, row, prev, dst, row_bytes, channels);
        row = dst;
      }
      if (ok) row_to_grey(row, out.ptr<unsigned char>(y), width, channels);
      prev = row;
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
