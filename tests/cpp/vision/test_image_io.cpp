// Image files: every unreadable file is an InputError; write/read round trips.
#include <gtest/gtest.h>
#include <libdeflate.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <tuple>
#include <utility>
#include <vector>

#include "../test_support.h"
#include "core/errors.h"
#include "sim/objects.h"
#include "vision/image_io.h"
#include "vision/png_grey.h"

using namespace vgrasp;
using vgrasp::test::TempDir;

namespace {

std::vector<char> read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<char>((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void write_bytes(const std::string& path, const std::vector<char>& b, std::size_t n) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(b.data(), static_cast<std::streamsize>(n));
}

cv::Mat test_grey() {
  RenderParams prm;
  prm.colour = false;
  prm.width = 160;
  prm.height = 120;
  prm.px_per_mm = 1.5;
  return render_object(object_spec("star").outline_mm, prm).image;
}

}  // namespace

TEST(ImageIO, MissingFile) {
  TempDir dir;
  const std::string path = dir.file("nope.png");
  VG_EXPECT_THROW_MSG(read_grey_image(path), InputError, path);
}

TEST(ImageIO, EmptyFile) {
  TempDir dir;
  const std::string path = dir.file("empty.png");
  write_bytes(path, {}, 0);
  VG_EXPECT_THROW_MSG(read_grey_image(path), InputError, "empty");
}

TEST(ImageIO, TextFile) {
  TempDir dir;
  const std::string path = dir.file("notes.png");
  vgrasp::test::write_text(path, "this is not an image\n");
  VG_EXPECT_THROW_MSG(read_grey_image(path), InputError, path);
  const std::string txt = dir.file("notes.txt");
  vgrasp::test::write_text(txt, "P5 nonsense");
  EXPECT_THROW(read_grey_image(txt), InputError);
}

TEST(ImageIO, DirectoryIsNotAnImage) {
  TempDir dir;
  EXPECT_THROW(read_grey_image(dir.path().string()), InputError);
}

TEST(ImageIO, TruncatedPng) {
  TempDir dir;
  const std::string good = dir.file("good.png");
  write_image(good, test_grey());
  ASSERT_NO_THROW(read_grey_image(good));
  const std::vector<char> bytes = read_bytes(good);
  ASSERT_GT(bytes.size(), 100u);
  for (std::size_t n : {bytes.size() / 2, bytes.size() - 1, bytes.size() - 12, std::size_t{20}, std::size_t{8}}) {
    SCOPED_TRACE(n);
    const std::string cut = dir.file("cut.png");
    write_bytes(cut, bytes, n);
    VG_EXPECT_THROW_MSG(read_grey_image(cut), InputError, "cut.png");
  }
}

TEST(ImageIO, TruncatedJpeg) {
  TempDir dir;
  const std::string good = dir.file("good.jpg");
  write_image(good, test_grey());
  ASSERT_NO_THROW(read_grey_image(good));
  const std::vector<char> bytes = read_bytes(good);
  const std::string cut = dir.file("cut.jpg");
  write_bytes(cut, bytes, bytes.size() / 2);
  EXPECT_THROW(read_grey_image(cut), InputError);
}

TEST(ImageIO, GreyPngRoundTripIsExact) {
  TempDir dir;
  const cv::Mat img = test_grey();
  const std::string path = dir.file("grey.png");
  write_image(path, img);
  EXPECT_FALSE(std::filesystem::exists(path + ".part"));
  const cv::Mat back = read_grey_image(path);
  ASSERT_EQ(back.type(), CV_8UC1);
  ASSERT_EQ(back.size(), img.size());
  EXPECT_EQ(cv::norm(back, img, cv::NORM_INF), 0.0);
}

TEST(ImageIO, ColourPngReadsAsItsGrey) {
  TempDir dir;
  RenderParams prm;
  prm.width = 96;
  prm.height = 64;
  prm.px_per_mm = 1.0;
  const cv::Mat rgb = render_object(object_spec("hexagon").outline_mm, prm).image;
  ASSERT_EQ(rgb.type(), CV_8UC3);
  const cv::Mat expect = to_grey(rgb).clone();
  const std::string path = dir.file("colour.png");
  write_image(path, rgb.clone());  // RGB order in memory (a copy: see WriteLeavesTheImageUntouched)
  const cv::Mat back = read_grey_image(path);
  ASSERT_EQ(back.size(), rgb.size());
  EXPECT_LE(cv::norm(back, expect, cv::NORM_INF), 1.0);  // the codec's own RGB -> grey rounds differently
}

TEST(ImageIO, WriteLeavesTheImageUntouched) {
  // write_image takes a const image: writing must not swap its channels to BGR in place.
  TempDir dir;
  cv::Mat rgb(4, 5, CV_8UC3, cv::Scalar(10, 20, 30));
  const cv::Mat before = rgb.clone();
  write_image(dir.file("x.png"), rgb);
  EXPECT_EQ(cv::norm(rgb, before, cv::NORM_INF), 0.0) << "first pixel now " << rgb.at<cv::Vec3b>(0, 0);
  // And the file holds the colours as given (R = 10, B = 30): red's luma weight is the larger.
  const cv::Mat back = read_grey_image(dir.file("x.png"));
  EXPECT_NEAR(back.at<uchar>(0, 0), 0.299 * 10 + 0.587 * 20 + 0.114 * 30, 1.0);
}

TEST(ImageIO, WriteErrors) {
  TempDir dir;
  const cv::Mat img = test_grey();
  EXPECT_THROW(write_image(dir.file("noext"), img), InputError);
  EXPECT_THROW(write_image(dir.file("x.unknownformat"), img), InputError);
  EXPECT_THROW(write_image(dir.file("empty.png"), cv::Mat()), InputError);
  EXPECT_THROW(write_image(dir.file("missing_dir/x.png"), img), InputError);
  EXPECT_FALSE(std::filesystem::exists(dir.file("empty.png")));
  EXPECT_FALSE(std::filesystem::exists(dir.file("x.unknownformat")));
}

TEST(ImageIO, OverwriteReplacesFile) {
  TempDir dir;
  const std::string path = dir.file("img.png");
  write_image(path, cv::Mat(10, 10, CV_8UC1, cv::Scalar(3)));
  write_image(path, cv::Mat(12, 8, CV_8UC1, cv::Scalar(200)));
  const cv::Mat back = read_grey_image(path);
  EXPECT_EQ(back.rows, 12);
  EXPECT_EQ(back.cols, 8);
  EXPECT_EQ(back.at<uchar>(5, 5), 200);
}

// The direct PNG-to-grey decoder gives OpenCV's pixels exactly: every colour type the fast
// path takes (grey, grey + alpha, RGB, RGBA), each filter strategy and compression level
// libpng writes, and files with chunks it must hand back to OpenCV (gAMA) or may skip (tEXt).
namespace {

std::uint32_t png_crc(const unsigned char* p, std::size_t n) {
  // CRC-32 (the PNG polynomial), bit by bit: small and independent of the decoder's.
  std::uint32_t crc = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < n; ++i) {
    crc ^= p[i];
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return crc ^ 0xFFFFFFFFu;
}

void put_chunk(std::vector<unsigned char>& out, const char* type, const std::vector<unsigned char>& body) {
  const std::uint32_t n = static_cast<std::uint32_t>(body.size());
  for (int s = 24; s >= 0; s -= 8) out.push_back(static_cast<unsigned char>(n >> s));
  const std::size_t at = out.size();
  out.insert(out.end(), type, type + 4);
  out.insert(out.end(), body.begin(), body.end());
  const std::uint32_t crc = png_crc(out.data() + at, out.size() - at);
  for (int s = 24; s >= 0; s -= 8) out.push_back(static_cast<unsigned char>(crc >> s));
}

// A PNG written here (not by libpng): 8-bit, any channel count, row y filtered with filter
// y mod 5 (None, Sub, Up, Average, Paeth), the stream split over IDAT chunks of `idat` bytes.
std::vector<unsigned char> encode_png(const cv::Mat& img, std::size_t idat) {
  const int c = img.channels(), w = img.cols, h = img.rows;
  const int colour = c == 1 ? 0 : c == 2 ? 4 : c == 3 ? 2 : 6;
  const std::size_t rb = static_cast<std::size_t>(w) * static_cast<std::size_t>(c);
  std::vector<unsigned char> raw, prev(rb, 0);
  for (int y = 0; y < h; ++y) {
    const unsigned char* r = img.ptr<unsigned char>(y);
    const int f = y % 5;
    raw.push_back(static_cast<unsigned char>(f));
    for (std::size_t i = 0; i < rb; ++i) {
      const int a = i >= static_cast<std::size_t>(c) ? r[i - static_cast<std::size_t>(c)] : 0, b = prev[i];
      const int cc = i >= static_cast<std::size_t>(c) ? prev[i - static_cast<std::size_t>(c)] : 0;
      int pred = 0;
      if (f == 1) pred = a;
      if (f == 2) pred = b;
      if (f == 3) pred = (a + b) / 2;
      if (f == 4) {
        const int p = a + b - cc, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - cc);
        pred = pa <= pb && pa <= pc ? a : pb <= pc ? b : cc;
      }
      raw.push_back(static_cast<unsigned char>(r[i] - pred));
    }
    prev.assign(r, r + rb);
  }
  libdeflate_compressor* z = libdeflate_alloc_compressor(6);
  std::vector<unsigned char> comp(libdeflate_zlib_compress_bound(z, raw.size()));
  comp.resize(libdeflate_zlib_compress(z, raw.data(), raw.size(), comp.data(), comp.size()));
  libdeflate_free_compressor(z);
  std::vector<unsigned char> out = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  std::vector<unsigned char> ihdr;
  for (std::uint32_t v : {static_cast<std::uint32_t>(w), static_cast<std::uint32_t>(h)})
    for (int s = 24; s >= 0; s -= 8) ihdr.push_back(static_cast<unsigned char>(v >> s));
  ihdr.insert(ihdr.end(), {8, static_cast<unsigned char>(colour), 0, 0, 0});
  put_chunk(out, "IHDR", ihdr);
  for (std::size_t at = 0; at < comp.size(); at += idat)
    put_chunk(out, "IDAT",
              std::vector<unsigned char>(comp.begin() + static_cast<std::ptrdiff_t>(at),
                                         comp.begin() + static_cast<std::ptrdiff_t>(std::min(comp.size(), at + idat))));
  put_chunk(out, "IEND", {});
  return out;
}

std::vector<unsigned char> with_chunk_after_ihdr(const std::vector<unsigned char>& png, const char* type,
                                                 const std::vector<unsigned char>& body) {
  std::vector<unsigned char> chunk;
  put_chunk(chunk, type, body);
  std::vector<unsigned char> out = png;
  out.insert(out.begin() + 33, chunk.begin(), chunk.end());  // after the signature and IHDR
  return out;
}

void write_bytes(const std::string& path, const std::vector<unsigned char>& b) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
}

void expect_same_as_opencv(const std::vector<unsigned char>& png, const std::string& path, const std::string& what,
                           bool direct) {
  cv::Mat direct_out;
  EXPECT_EQ(decode_png_grey(png.data(), png.size(), direct_out, kMaxImagePixels) == PngGrey::kDecoded, direct) << what;
  {
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    f.write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
  }
  const cv::Mat ours = read_grey_image(path);
  const cv::Mat ref = cv::imdecode(png, cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(ref.empty()) << what;
  ASSERT_EQ(ours.size(), ref.size()) << what;
  ASSERT_EQ(ours.type(), CV_8UC1) << what;
  EXPECT_EQ(cv::norm(ours, ref, cv::NORM_INF), 0.0) << what;
  if (direct) {
    EXPECT_EQ(cv::norm(direct_out, ref, cv::NORM_INF), 0.0) << what;
  }
}

}  // namespace

TEST(ImageIO, DirectPngDecodeMatchesOpenCV) {
  TempDir dir;
  cv::RNG rng(7);
  // A camera-like render (smooth areas, edges, noise) and pure noise (every filter, every grey).
  cv::Mat render = test_grey(), noise(37, 53, CV_8UC3);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
  RenderParams prm;
  prm.width = 203;
  prm.height = 151;
  prm.px_per_mm = 1.7;
  const cv::Mat colour = render_object(object_spec("cross").outline_mm, prm).image;  // 8-bit RGB
  int cases = 0;
  for (const cv::Mat& base : {colour, noise}) {
    cv::Mat grey, ga, rgba;
    cv::cvtColor(base, grey, cv::COLOR_RGB2GRAY);
    cv::cvtColor(base, rgba, cv::COLOR_RGB2RGBA);
    cv::Mat alpha(base.size(), CV_8UC1);
    rng.fill(alpha, cv::RNG::UNIFORM, 0, 256);
    cv::Mat ch[4];
    cv::split(rgba, ch);
    ch[3] = alpha;
    cv::merge(ch, 4, rgba);
    const cv::Mat ga_planes[2] = {grey, alpha};
    cv::merge(ga_planes, 2, ga);
    for (const cv::Mat& img : {grey, ga, base, rgba}) {
      const std::string what = "channels " + std::to_string(img.channels());
      for (std::size_t idat : {std::size_t{1} << 30, std::size_t{97}}) {  // one IDAT chunk, many
        expect_same_as_opencv(encode_png(img, idat), dir.file("t.png"),
                              what + ", every filter, IDAT " + std::to_string(idat), true);
        ++cases;
      }
      if (img.channels() == 2) continue;  // OpenCV writes no grey + alpha
      for (int strategy : {cv::IMWRITE_PNG_STRATEGY_DEFAULT, cv::IMWRITE_PNG_STRATEGY_FILTERED,
                           cv::IMWRITE_PNG_STRATEGY_RLE, cv::IMWRITE_PNG_STRATEGY_FIXED})
        for (int level : {0, 1, 9}) {
          std::vector<unsigned char> png;
          cv::Mat bgr = img;  // imencode takes BGR(A); the test only needs some colour image
          ASSERT_TRUE(
              cv::imencode(".png", bgr, png, {cv::IMWRITE_PNG_COMPRESSION, level, cv::IMWRITE_PNG_STRATEGY, strategy}));
          expect_same_as_opencv(
              png, dir.file("t.png"),
              what + ", libpng strategy " + std::to_string(strategy) + ", level " + std::to_string(level), true);
          ++cases;
        }
    }
  }
  // The render of the first test, and the same file with a text chunk (skipped) and a gAMA chunk (OpenCV's path).
  std::vector<unsigned char> png;
  ASSERT_TRUE(cv::imencode(".png", colour, png));
  expect_same_as_opencv(with_chunk_after_ihdr(png, "tEXt", {'a', 0, 'b'}), dir.file("t.png"), "tEXt", true);
  expect_same_as_opencv(with_chunk_after_ihdr(png, "gAMA", {0, 0, 0xB1, 0x8F}), dir.file("t.png"), "gAMA", false);
  EXPECT_EQ(cases, 2 * (4 * 2 + 3 * 4 * 3));
}

namespace {

// Chunks of a PNG, as (type, body) pairs, and back: for files damaged on purpose.
std::vector<std::pair<std::string, std::vector<unsigned char>>> chunks_of(const std::vector<unsigned char>& png) {
  std::vector<std::pair<std::string, std::vector<unsigned char>>> out;
  for (std::size_t pos = 8; pos + 12 <= png.size();) {
    const std::size_t len = (std::size_t{png[pos]} << 24) | (std::size_t{png[pos + 1]} << 16) |
                            (std::size_t{png[pos + 2]} << 8) | std::size_t{png[pos + 3]};
    out.emplace_back(std::string(png.begin() + static_cast<std::ptrdiff_t>(pos + 4),
                                 png.begin() + static_cast<std::ptrdiff_t>(pos + 8)),
                     std::vector<unsigned char>(png.begin() + static_cast<std::ptrdiff_t>(pos + 8),
                                                png.begin() + static_cast<std::ptrdiff_t>(pos + 8 + len)));
    pos += 12 + len;
  }
  return out;
}

std::vector<unsigned char> png_of(const std::vector<std::pair<std::string, std::vector<unsigned char>>>& chunks) {
  std::vector<unsigned char> out = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  for (const auto& [type, body] : chunks) put_chunk(out, type.c_str(), body);
  return out;
}

// The reader's outcome on a file equals OpenCV's: the same pixels, or an InputError where OpenCV gives nothing.
void expect_reader_agrees(const std::vector<unsigned char>& png, const std::string& path, const std::string& what) {
  write_bytes(path, png);
  cv::Mat ref;
  try {
    ref = cv::imdecode(png, cv::IMREAD_GRAYSCALE);
  } catch (const cv::Exception&) {
    ref.release();
  }
  if (ref.empty()) {
    EXPECT_THROW(read_grey_image(path), InputError) << what;
    return;
  }
  cv::Mat ours;
  ASSERT_NO_THROW(ours = read_grey_image(path)) << what;
  ASSERT_EQ(ours.size(), ref.size()) << what;
  EXPECT_EQ(cv::norm(ours, ref, cv::NORM_INF), 0.0) << what;
}

}  // namespace

TEST(ImageIO, DirectPngDecodeRefusesDamage) {
  TempDir dir;
  const std::string path = dir.file("bad.png");
  std::vector<unsigned char> png;
  ASSERT_TRUE(cv::imencode(".png", test_grey(), png, {cv::IMWRITE_PNG_COMPRESSION, 1}));
  cv::Mat out;
  // A flipped bit inside the compressed data: the chunk's CRC no longer matches, so the
  // file goes to OpenCV, which refuses it too; either way an InputError, never an image.
  std::vector<unsigned char> bad = png;
  bad[bad.size() / 2] ^= 0x10;
  EXPECT_EQ(decode_png_grey(bad.data(), bad.size(), out, kMaxImagePixels), PngGrey::kNotCovered);
  write_bytes(path, bad);
  EXPECT_THROW(read_grey_image(path), InputError);

  const auto chunks = chunks_of(png);
  ASSERT_EQ(chunks.front().first, "IHDR");
  auto with_ihdr = [&](std::uint32_t w, std::uint32_t h, int depth, int colour, int interlace) {
    auto c = chunks;
    auto& b = c.front().second;
    for (int i = 0; i < 4; ++i) {
      b[static_cast<std::size_t>(i)] = static_cast<unsigned char>(w >> (24 - 8 * i));
      b[static_cast<std::size_t>(4 + i)] = static_cast<unsigned char>(h >> (24 - 8 * i));
    }
    b[8] = static_cast<unsigned char>(depth);
    b[9] = static_cast<unsigned char>(colour);
    b[12] = static_cast<unsigned char>(interlace);
    return c;
  };
  // A header stating far more pixels than the file can hold: refused before any allocation,
  // whether the path would decode it or leave it to OpenCV (16-bit, interlaced).
  for (const auto& [w, h, depth, interlace] : {std::tuple<std::uint32_t, std::uint32_t, int, int>{6000, 6000, 8, 0},
                                               {6000, 6000, 16, 0},
                                               {6000, 6000, 8, 1},
                                               {20000, 20000, 8, 0}}) {
    const auto f = png_of(with_ihdr(w, h, depth, 0, interlace));
    int ww = 0, hh = 0;
    const PngGrey r = decode_png_grey(f.data(), f.size(), out, kMaxImagePixels, &ww, &hh);
    EXPECT_EQ(r, static_cast<double>(w) * h > kMaxImagePixels ? PngGrey::kTooLarge : PngGrey::kCorrupt)
        << w << "x" << h;
    EXPECT_EQ(ww, static_cast<int>(w));
    EXPECT_EQ(hh, static_cast<int>(h));
    write_bytes(path, f);
    EXPECT_THROW(read_grey_image(path), InputError);
  }
  // Wider than libpng allows (a million pixels a side) and forbidden depth/colour pairs: OpenCV's outcome.
  for (const auto& c : {with_ihdr(1000001, 1, 8, 0, 0), with_ihdr(64, 48, 8, 1, 0), with_ihdr(64, 48, 4, 2, 0),
                        with_ihdr(64, 48, 8, 0, 2)}) {
    const auto f = png_of(c);
    EXPECT_EQ(decode_png_grey(f.data(), f.size(), out, kMaxImagePixels), PngGrey::kNotCovered);
    expect_reader_agrees(f, path, "bad header");
  }
  // The right size but another layout than the data: interlaced, 16-bit, palette. OpenCV decides.
  for (const auto& c : {with_ihdr(64, 48, 8, 0, 1), with_ihdr(32, 48, 16, 0, 0), with_ihdr(64, 48, 8, 3, 0)})
    expect_reader_agrees(png_of(c), path, "relabelled header");

  // Truncated compressed data with valid CRCs (IEND present): OpenCV refuses it, and so does the reader.
  std::size_t idat_at = 0;
  for (std::size_t i = 0; i < chunks.size(); ++i)
    if (chunks[i].first == "IDAT") idat_at = i;
  ASSERT_GT(idat_at, 0u);
  for (std::size_t keep :
       {std::size_t{0}, std::size_t{2}, chunks[idat_at].second.size() / 2, chunks[idat_at].second.size() - 1}) {
    auto c = chunks;
    c[idat_at].second.resize(keep);
    const auto f = png_of(c);
    EXPECT_NE(decode_png_grey(f.data(), f.size(), out, kMaxImagePixels), PngGrey::kDecoded) << keep;
    expect_reader_agrees(f, path, "IDAT cut to " + std::to_string(keep));
  }
  // No IDAT, a chunk length running past the end, a bad CRC on an ancillary chunk, IDATs
  // split by another chunk, EXIF, data after the stream's end: OpenCV decides each.
  {
    auto c = chunks;
    c.erase(c.begin() + static_cast<std::ptrdiff_t>(idat_at));
    expect_reader_agrees(png_of(c), path, "no IDAT");
  }
  {
    auto f = png;
    f[33 + 3] = 0xFF;  // the first IDAT's length (right after IHDR) points past the end
    EXPECT_EQ(decode_png_grey(f.data(), f.size(), out, kMaxImagePixels), PngGrey::kNotCovered);
    expect_reader_agrees(f, path, "long chunk");
  }
  {
    auto f = with_chunk_after_ihdr(png, "tEXt", {'a', 0, 'b'});
    f[33 + 8] ^= 1;  // the text, so its CRC fails
    EXPECT_EQ(decode_png_grey(f.data(), f.size(), out, kMaxImagePixels), PngGrey::kNotCovered);
    expect_reader_agrees(f, path, "bad ancillary CRC");
  }
  {
    const auto& z = chunks[idat_at].second;
    auto c = chunks;
    c[idat_at].second.assign(z.begin(), z.begin() + static_cast<std::ptrdiff_t>(z.size() / 2));
    c.insert(c.begin() + static_cast<std::ptrdiff_t>(idat_at) + 1, {"tEXt", {'a', 0, 'b'}});
    c.insert(c.begin() + static_cast<std::ptrdiff_t>(idat_at) + 2,
             {"IDAT", std::vector<unsigned char>(z.begin() + static_cast<std::ptrdiff_t>(z.size() / 2), z.end())});
    const auto f = png_of(c);
    EXPECT_EQ(decode_png_grey(f.data(), f.size(), out, kMaxImagePixels), PngGrey::kNotCovered);
    expect_reader_agrees(f, path, "split IDAT");
  }
  {
    // EXIF with orientation 3 (rotated 180 degrees): OpenCV turns the image, so the reader leaves it to OpenCV.
    const std::vector<unsigned char> exif = {'M', 'M', 0, 42, 0, 0, 0, 8, 0, 1, 0x01, 0x12, 0,
                                             3,   0,   0, 0,  1, 0, 3, 0, 0, 0, 0,    0,    0};
    const auto f = with_chunk_after_ihdr(png, "eXIf", exif);
    EXPECT_EQ(decode_png_grey(f.data(), f.size(), out, kMaxImagePixels), PngGrey::kNotCovered);
    expect_reader_agrees(f, path, "eXIf");
  }
  {
    auto c = chunks;
    c[idat_at].second.insert(c[idat_at].second.end(), {1, 2, 3, 4});
    expect_reader_agrees(png_of(c), path, "bytes after the stream");
  }
}
