// Binary masks as runs of set pixels, row by row, and the operations the segmentation and
// the contour extraction need on them: connected parts, holes, dilation and erosion by
// shapes made of centred rows (OpenCV's ellipses, the chamfer distance's octagons). An
// object's mask has a few runs per row, so these cost about its outline's length, where
// the same operations on a byte image cost its box's area. Results are the byte
// operations' pixels exactly (tests/cpp/vision/test_runs.cpp checks them against OpenCV
// and the byte filters).
#pragma once

#include <algorithm>
#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

namespace vgrasp {

/// Set pixels x0 .. x1 - 1 of one row.
struct Run {
  int x0, x1;
};

/// A width x height binary mask: each row's runs in increasing x, disjoint and not touching
/// (a zero pixel between two runs). Built row by row (add_run, then end_row, for rows 0 ..
/// height - 1 in order); rows are views into one array, so a mask reused across calls
/// allocates nothing once its size is stable.
class RunMask {
 public:
  /// An empty mask of the given size, no rows built yet.
  void reset(int width, int height);
  /// Appends x0 .. x1 - 1 (x0 < x1, at or right of the row's last run) to the row being
  /// built, joined to the last run if it touches it.
  void add_run(int x0, int x1) {
    if (!runs_.empty() && static_cast<int>(runs_.size()) > start_.back() && runs_.back().x1 >= x0) {
      runs_.back().x1 = std::max(runs_.back().x1, x1);
      return;
    }
    push(runs_, x0, x1);
  }
  /// v.push_back({x0, x1}), written in place: a Run assembled from two ints and then
  /// copied as one 8-byte value stalls the store buffer, a cost that showed in profiles.
  static void push(std::vector<Run>& v, int x0, int x1) {
    Run& r = v.emplace_back();
    r.x0 = x0;
    r.x1 = x1;
  }
  void end_row() { start_.push_back(static_cast<int>(runs_.size())); }

  int width() const { return width_; }
  int height() const { return height_; }
  const Run* begin(int y) const { return runs_.data() + start_[static_cast<std::size_t>(y)]; }
  const Run* end(int y) const { return runs_.data() + start_[static_cast<std::size_t>(y) + 1]; }
  int row_runs(int y) const { return start_[static_cast<std::size_t>(y) + 1] - start_[static_cast<std::size_t>(y)]; }
  std::size_t total_runs() const { return runs_.size(); }
  bool empty() const { return runs_.empty(); }
  bool test(int x, int y) const;
  void swap(RunMask& o) {
    std::swap(width_, o.width_);
    std::swap(height_, o.height_);
    runs_.swap(o.runs_);
    start_.swap(o.start_);
  }

  /// The non-zero pixels of an 8-bit image.
  void from_bytes(const cv::Mat& m) { from_bytes(m, 0, 0, m.cols, m.rows); }
  /// The same on a width x height frame that holds m with its (0, 0) at (ox, oy), m inside
  /// the frame; the rest of the frame unset.
  void from_bytes(const cv::Mat& m, int ox, int oy, int width, int height);
  /// The pixels of src inside `rect` (which lies inside src's frame), on rect's frame.
  void crop(const RunMask& src, const cv::Rect& rect);
  /// Sets the mask's pixels to `value` in m (CV_8UC1), the mask's (0, 0) at m's (ox, oy),
  /// the mask's pixels inside m; other pixels are left as they are.
  void paint(cv::Mat& m, int ox = 0, int oy = 0, unsigned char value = 255) const;

 private:
  int width_ = 0, height_ = 0;
  std::vector<Run> runs_;
  std::vector<int> start_;  // row y's runs are runs_[start_[y] .. start_[y + 1])
};

/// Pixel count, coordinate sums and bounding box of a mask (the integers cv::moments and
/// cv::boundingRect give).
struct RunMoments {
  long long area = 0, sum_x = 0, sum_y = 0;
  int x_lo = 0, x_hi = -1, y_lo = 0, y_hi = -1;
};
RunMoments run_moments(const RunMask& m);

/// A shape of centred rows: row i (dy = i - r, i = 0 .. 2 r) covers dx = -half[i] .. half[i],
/// or nothing for half[i] < 0.
using RowShape = std::vector<int>;
/// The rows of cv::getStructuringElement(MORPH_ELLIPSE, k x k), k odd (every row of OpenCV's
/// ellipse is one centred run: InputError otherwise; test_runs.cpp checks k up to 41).
RowShape ellipse_shape(int k);
/// One pixel in the fixed point of OpenCV's 3 x 3 chamfer distance (cv::distanceTransform
/// with DIST_L2, DIST_MASK_3: 0.955 per straight step, 1.3693 per diagonal one, as
/// 62587 and 89738 in 1/65536 px).
constexpr std::int64_t kChamferOne = 65536;
/// The pixels within `limit` (in 1/65536 px) of the centre in that metric: the pixels whose
/// cv::distanceTransform from a mask is at most limit / 65536 are the mask dilated by this
/// shape (test_runs.cpp checks it).
RowShape chamfer_shape(std::int64_t limit);

/// Working memory of the run operations.
struct RunScratch {
  std::vector<Run> a, b;
  std::vector<int> stack, row_of, start, lo, hi, multi, broken, half, x0, x1;
  std::vector<unsigned char> flag;
  RunMask tmp;
};

/// out = src dilated (erode = false) or eroded by `shape`, on a width x height frame whose
/// pixel (x, y) is src's (x + ox, y + oy). Dilation: src's pixels beyond its frame are
/// unset. Erosion: they are set (a run reaching src's left or right edge goes on beyond it,
/// rows beyond its top and bottom are full), the border OpenCV gives a region of interest
/// whose parent src is.
void morph(const RunMask& src, const RowShape& shape, bool erode, int ox, int oy, int width, int height, RunMask& out,
           RunScratch& s);

/// The pixels of one 8-bit row whose grey lies in [lo, lo + range] (as unsigned differences:
/// how cv::floodFill tests a fixed range), found 16 at a time where OpenCV has SIMD.
struct GreyRange {
  const unsigned char* row;
  unsigned char lo, range;
  bool in(int x) const { return static_cast<unsigned char>(row[x] - lo) <= range; }
  /// The first x in [x, end) whose pixel is in the range (want = true) or not; end if none.
  int next(int x, int end, bool want) const;
  /// The smallest x0 <= x whose pixels x0 .. x are all in the range (pixel x is).
  int start_of(int x) const;
};

/// Working memory of flood_fill.
struct FloodScratch {
  std::vector<std::vector<Run>> rows;  // each row's runs found so far, in increasing x
  struct Span {
    int y, x0, x1;
  };
  std::vector<Span> stack;
};

/// The pixels of an 8-bit grey image connected to `seed` (4- or 8-connected) whose grey
/// lies in [lo, hi] (the seed's included), as cv::floodFill with FLOODFILL_FIXED_RANGE
/// finds them, into `out` (the image's frame) and their bounding box. Returns false, out
/// and box then undefined, as soon as the region reaches the image's border.
bool flood_fill(const cv::Mat& grey, cv::Point seed, int lo, int hi, int connectivity, RunMask& out, cv::Rect& box,
                FloodScratch& s);

/// Keeps the 8-connected part of m holding pixel (x, y); m stays as it is if (x, y) is unset.
void keep_component(RunMask& m, int x, int y, RunScratch& s);

/// Sets the holes of m: the unset pixels not 4-connected to the outside of its frame.
void fill_holes(RunMask& m, RunScratch& s);

/// Calls f(x0, x1) for each run of row y of a minus row y of b (both of one width), in
/// increasing x.
template <typename F>
void for_each_difference(const RunMask& a, const RunMask& b, int y, F&& f) {
  const Run* q = b.begin(y);
  const Run* qe = b.end(y);
  for (const Run* p = a.begin(y); p != a.end(y); ++p) {
    int x = p->x0;
    while (q != qe && q->x1 <= x) ++q;
    for (const Run* r = q; r != qe && r->x0 < p->x1; ++r) {
      if (r->x0 > x) f(x, r->x0);
      x = std::max(x, r->x1);
    }
    if (x < p->x1) f(x, p->x1);
  }
}

}  // namespace vgrasp
