// A direct PNG-to-grey decoder for the common camera-image case: 8-bit grey, grey+alpha,
// RGB or RGBA, not interlaced, without colour-space chunks. The whole compressed stream
// is inflated in one call (Intel ISA-L), each row is unfiltered (SSE2, SSSE3 where the
// processor has it) into one of two row buffers and written grey straight into the
// result, so no colour image is ever made.
//
// The result is identical, pixel for pixel, to OpenCV's cv::imdecode(..., IMREAD_GRAYSCALE)
// (libpng's rgb_to_gray with OpenCV's weights, alpha stripped): tests/cpp/vision checks
// that on every colour type and filter. Any file this path does not cover, or whose data
// do not check out (CRC, stream, sizes), is left to OpenCV, which decodes it or reports it.
// One exception: a stream with an incomplete Huffman code (unused codewords), which no
// common encoder writes and zlib refuses, is inflated here if its checksums are right.
#pragma once

#include <cstddef>
#include <opencv2/core.hpp>

namespace vgrasp {

enum class PngGrey {
  kDecoded,     ///< `out` holds the image
  kNotCovered,  ///< not a PNG, or one this path leaves to OpenCV (`out` unspecified)
  kCorrupt,     ///< a PNG that no decoder can read: its data cannot fill the stated size
  kTooLarge,    ///< the header states more than `max_pixels` pixels (`width`, `height` set)
};

/// Decodes `size` bytes of PNG data to 8-bit grey into `out`. Left to OpenCV (kNotCovered):
/// a bit depth other than 8, a palette, interlacing, a chunk that changes the grey levels
/// (gAMA, sRGB, iCCP, cHRM, cICP, tRNS), EXIF (OpenCV applies its orientation), an
/// animation or unknown chunk, a CRC error, chunks out of order, a stream that does not
/// inflate to exactly the stated size. Before anything is allocated the header is
/// checked, for every PNG (also those left to OpenCV): more than `max_pixels` pixels is
/// kTooLarge, and a stated size that the file's bytes cannot inflate to (deflate expands
/// at most about 1032:1) is kCorrupt, so a small hostile file allocates nothing large.
PngGrey decode_png_grey(const unsigned char* data, std::size_t size, cv::Mat& out, double max_pixels,
                        int* width = nullptr, int* height = nullptr);

}  // namespace vgrasp
