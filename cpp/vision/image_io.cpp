#include "vision/image_io.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "core/errors.h"
#include "vision/png_grey.h"

namespace vgrasp {

namespace {

bool starts_with(const std::vector<unsigned char>& b, std::initializer_list<unsigned char> magic) {
  if (b.size() < magic.size()) return false;
  std::size_t i = 0;
  for (unsigned char m : magic)
    if (b[i++] != m) return false;
  return true;
}

// Codecs decode a truncated JPEG with a warning and grey rows instead of failing;
// check the end markers ourselves so that a cut-off file is an error, not an image.
void check_not_truncated(const std::vector<unsigned char>& b, const std::string& path) {
  if (starts_with(b, {0xFF, 0xD8, 0xFF})) {  // JPEG: EOI marker FF D9 near the end
    std::size_t end = b.size();
    while (end > 2 && b[end - 1] == 0x00) --end;
    if (end < 4 || !(b[end - 2] == 0xFF && b[end - 1] == 0xD9))
      throw InputError("image '" + path + "' is truncated (JPEG without its end marker)");
  } else if (starts_with(b, {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'})) {  // PNG: an IEND chunk
    // Searched from the end, where a whole file has it, so a whole file costs a few comparisons.
    static const unsigned char iend[] = {'I', 'E', 'N', 'D', 0xAE, 0x42, 0x60, 0x82};
    const auto it = std::search(b.rbegin(), b.rend(), std::rbegin(iend), std::rend(iend));
    if (it == b.rend()) throw InputError("image '" + path + "' is truncated (PNG without its IEND chunk)");
  } else if (starts_with(b, {'B', 'M'}) && b.size() >= 6) {  // BMP: the header states the file's size
    const std::size_t stated = static_cast<std::size_t>(b[2]) | (static_cast<std::size_t>(b[3]) << 8) |
                               (static_cast<std::size_t>(b[4]) << 16) | (static_cast<std::size_t>(b[5]) << 24);
    if (stated > b.size()) throw InputError("image '" + path + "' is truncated (BMP shorter than its header says)");
  }
}

}  // namespace

cv::Mat read_grey_image(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError("'" + path + "' is a folder, not an image file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot open image '" + path + "'");
  // One read of the whole file (its size from the file system; a file that changes size
  // while it is read is read to its end all the same).
  std::vector<unsigned char> bytes;
  try {
    const auto n = std::filesystem::file_size(path, ec);
    if (!ec && n > 0) {
      bytes.resize(static_cast<std::size_t>(n));
      in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(n));
      bytes.resize(static_cast<std::size_t>(in.gcount()));
    }
    if (in.good()) bytes.insert(bytes.end(), std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  } catch (const std::exception& e) {
    throw InputError("cannot read image '" + path + "': " + e.what());
  }
  if (in.bad()) throw InputError("cannot read image '" + path + "'");
  if (bytes.empty()) throw InputError("image '" + path + "' is empty (0 bytes)");
  check_not_truncated(bytes, path);
  cv::Mat img;
  // The direct PNG-to-grey path first (the same pixels as OpenCV's); anything it does not cover goes to OpenCV.
  // Its header checks come first for every PNG, so that a hostile header allocates nothing.
  int png_w = 0, png_h = 0;
  const PngGrey png = decode_png_grey(bytes.data(), bytes.size(), img, kMaxImagePixels, &png_w, &png_h);
  if (png == PngGrey::kTooLarge) check_image_size(png_w, png_h, path);
  if (png == PngGrey::kCorrupt)
    throw InputError("image '" + path + "' is corrupt (PNG whose data cannot fill its stated " + std::to_string(png_w) +
                     "x" + std::to_string(png_h) + " pixels)");
  if (png != PngGrey::kDecoded) {
    try {
      img = cv::imdecode(bytes, cv::IMREAD_GRAYSCALE);
    } catch (const cv::Exception&) {
      img.release();
    }
  }
  if (img.empty()) throw InputError("'" + path + "' is not an image file that can be decoded (or it is corrupt)");
  check_image_size(img.cols, img.rows, path);
  return img;
}

void check_image_size(int width, int height, const std::string& what) {
  if (static_cast<double>(width) * height > kMaxImagePixels)
    throw InputError(what + ": " + std::to_string(width) + "x" + std::to_string(height) +
                     " is larger than the 40-megapixel limit; scale the image down");
}

cv::Mat to_grey(const cv::Mat& image, bool rgb_order) {
  if (image.empty()) throw InputError("image is empty");
  check_image_size(image.cols, image.rows, "image");
  if (image.depth() != CV_8U)
    throw InputError("image: expected 8-bit data (uint8), got depth code " + std::to_string(image.depth()));
  cv::Mat grey;
  switch (image.channels()) {
    case 1:
      return image;
    case 3:
      cv::cvtColor(image, grey, rgb_order ? cv::COLOR_RGB2GRAY : cv::COLOR_BGR2GRAY);
      return grey;
    case 4:
      cv::cvtColor(image, grey, rgb_order ? cv::COLOR_RGBA2GRAY : cv::COLOR_BGRA2GRAY);
      return grey;
    default:
      throw InputError("image: expected 1, 3 or 4 channels, got " + std::to_string(image.channels()));
  }
}

void write_image(const std::string& path, const cv::Mat& image, bool rgb_order) {
  if (image.empty()) throw InputError("write_image: the image is empty");
  cv::Mat out;  // never convert in place: the caller's (possibly numpy-owned) pixels stay as they are
  if (image.channels() == 3 && rgb_order)
    cv::cvtColor(image, out, cv::COLOR_RGB2BGR);
  else
    out = image;
  std::vector<unsigned char> buf;
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos)
    throw InputError("write_image: '" + path + "' has no file extension to choose a format");
  bool ok = false;
  try {
    ok = cv::imencode(path.substr(dot), out, buf);
  } catch (const cv::Exception&) {
    ok = false;
  }
  if (!ok) throw InputError("write_image: cannot encode an image as '" + path.substr(dot) + "'");
  const std::string tmp = path + ".part";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw InputError("write_image: cannot open '" + tmp + "' for writing");
    f.write(reinterpret_cast<const char*>(buf.data()), static_cast<std::streamsize>(buf.size()));
    if (!f) {
      f.close();
      std::remove(tmp.c_str());
      throw InputError("write_image: cannot write '" + path + "'");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw InputError("write_image: cannot move the image into place at '" + path + "'");
  }
}

}  // namespace vgrasp
