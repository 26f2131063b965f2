// Image files: every unreadable file is an InputError; write/read round trips.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "../test_support.h"
#include "core/errors.h"
#include "sim/objects.h"
#include "vision/image_io.h"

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
