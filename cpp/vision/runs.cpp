#include "vision/runs.h"

#include <algorithm>
#include <climits>
#include <cstring>
#include <opencv2/core/hal/intrin.hpp>
#include <opencv2/imgproc.hpp>

#include "core/errors.h"

namespace vgrasp {

void RunMask::reset(int width, int height) {
  width_ = width;
  height_ = height;
  runs_.clear();
  start_.clear();
  start_.push_back(0);
}

bool RunMask::test(int x, int y) const {
  if (y < 0 || y >= height_ || static_cast<int>(start_.size()) <= y + 1) return false;
  for (const Run* r = begin(y); r != end(y); ++r) {
    if (r->x0 > x) return false;
    if (x < r->x1) return true;
  }
  return false;
}

void RunMask::from_bytes(const cv::Mat& m, int ox, int oy, int width, int height) {
  if (m.type() != CV_8UC1) throw InputError("runs: expected an 8-bit mask");
  if (ox < 0 || oy < 0 || ox + m.cols > width || oy + m.rows > height)
    throw InputError("runs: the mask does not fit its frame");
  reset(width, height);
  for (int y = 0; y < oy; ++y) end_row();
  const int w = m.cols;
  for (int y = 0; y < m.rows; ++y) {
    const unsigned char* p = m.ptr<unsigned char>(y);
    bool in = false;  // inside a run that started at x0
    int x0 = 0, x = 0;
    // Takes the transitions of `bits` (bit i: pixel x + i is set), n pixels of them.
    auto scan = [&](std::uint64_t bits, int n) {
      const std::uint64_t all = n == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << n) - 1;
      int pos = 0;
      while (pos < n) {
        // The next pixel of the other kind: unset inside a run, set outside one.
        const std::uint64_t rest = ((in ? ~bits : bits) & all) >> pos;
        if (rest == 0) break;
        pos += __builtin_ctzll(rest);
        if (in)
          add_run(ox + x0, ox + x + pos);
        else
          x0 = x + pos;
        in = !in;
      }
    };
#if CV_SIMD128
    // 64 pixels at a time: their set/unset bits from four 16-byte compares.
    const cv::v_uint8x16 zero = cv::v_setzero_u8();
    for (; x + 64 <= w; x += 64) {
      std::uint64_t bits = 0;
      for (int i = 0; i < 4; ++i) {
        const unsigned z = static_cast<unsigned>(cv::v_signmask(cv::v_load(p + x + 16 * i) == zero));
        bits |= static_cast<std::uint64_t>(~z & 0xFFFFu) << (16 * i);
      }
      if (bits == (in ? ~std::uint64_t{0} : 0)) continue;  // no transition
      scan(bits, 64);
    }
#endif
    for (; x < w; x += 64) {
      const int n = std::min(64, w - x);
      std::uint64_t bits = 0;
      for (int i = 0; i < n; ++i) bits |= static_cast<std::uint64_t>(p[x + i] != 0) << i;
      scan(bits, n);
    }
    if (in) add_run(ox + x0, ox + w);
    end_row();
  }
  for (int y = oy + m.rows; y < height; ++y) end_row();
}

void RunMask::crop(const RunMask& src, const cv::Rect& rect) {
  reset(rect.width, rect.height);
  for (int y = 0; y < rect.height; ++y) {
    for (const Run* q = src.begin(rect.y + y); q != src.end(rect.y + y); ++q) {
      const int a = std::max(q->x0, rect.x), b = std::min(q->x1, rect.x + rect.width);
      if (a < b) add_run(a - rect.x, b - rect.x);
    }
    end_row();
  }
}

void RunMask::paint(cv::Mat& m, int ox, int oy, unsigned char value) const {
  for (int y = 0; y < height_; ++y) {
    if (row_runs(y) == 0) continue;
    unsigned char* p = m.ptr<unsigned char>(oy + y) + ox;
    for (const Run* r = begin(y); r != end(y); ++r)
      std::memset(p + r->x0, value, static_cast<std::size_t>(r->x1 - r->x0));
  }
}

RunMoments run_moments(const RunMask& m) {
  RunMoments mo;
  mo.x_lo = m.width();
  mo.y_lo = m.height();
  for (int y = 0; y < m.height(); ++y) {
    if (m.row_runs(y) == 0) continue;
    for (const Run* r = m.begin(y); r != m.end(y); ++r) {
      const long long n = r->x1 - r->x0;
      mo.area += n;
      mo.sum_x += n * (r->x0 + r->x1 - 1) / 2;  // x0 + .. + x1 - 1 (n (x0 + x1 - 1) is even)
      mo.sum_y += n * y;
    }
    mo.x_lo = std::min(mo.x_lo, m.begin(y)->x0);
    mo.x_hi = std::max(mo.x_hi, (m.end(y) - 1)->x1 - 1);
    mo.y_lo = std::min(mo.y_lo, y);
    mo.y_hi = y;
  }
  return mo;
}

RowShape ellipse_shape(int k) {
  if (k < 1 || k % 2 == 0) throw InputError("runs: expected an odd ellipse size");
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(k, k));
  const int r = k / 2;
  RowShape half(static_cast<std::size_t>(k), -1);
  for (int i = 0; i < k; ++i) {
    const unsigned char* kr = kernel.ptr<unsigned char>(i);
    int j1 = -1, j2 = -1, n = 0;
    for (int j = 0; j < k; ++j)
      if (kr[j]) {
        if (j1 < 0) j1 = j;
        j2 = j;
        ++n;
      }
    if (j1 < 0) continue;
    if (j1 + j2 != 2 * r || n != j2 - j1 + 1) throw InputError("runs: OpenCV's ellipse has a row that is not centred");
    half[static_cast<std::size_t>(i)] = r - j1;
  }
  return half;
}

RowShape chamfer_shape(std::int64_t limit) {
  constexpr std::int64_t kStraight = 62587, kDiagonal = 89738;  // OpenCV's DIST_L2 3 x 3 weights in 1/65536 px
  if (limit < 0) return RowShape{-1};
  // A step of (dx, dy), dx, dy >= 0, costs kDiagonal min(dx, dy) + kStraight |dx - dy|:
  // growing with dx for each dy, so each row of the shape is one centred run.
  auto cost = [&](std::int64_t dx, std::int64_t dy) {
    const std::int64_t lo = std::min(dx, dy), hi = std::max(dx, dy);
    return kDiagonal * lo + kStraight * (hi - lo);
  };
  const int r = static_cast<int>(limit / kStraight);
  RowShape half(static_cast<std::size_t>(2 * r + 1), -1);
  for (int dy = 0; dy <= r; ++dy) {
    int h = -1;
    while (cost(h + 1, dy) <= limit) ++h;
    half[static_cast<std::size_t>(r + dy)] = half[static_cast<std::size_t>(r - dy)] = h;
  }
  return half;
}

namespace {

constexpr int kFar = INT_MAX / 4;  // beyond every frame; three of it still fit an int

// Appends [x0, x1) clipped to [0, width) to out's row being built, if anything is left.
inline void emit(RunMask& out, int x0, int x1, int width) {
  x0 = std::max(x0, 0);
  x1 = std::min(x1, width);
  if (x0 < x1) out.add_run(x0, x1);
}

// One row of a dilation: the union of src's rows y + oy + i - r (i over the shape's
// rows), each run widened by the row's half-width.
void dilate_row(const RunMask& src, const RowShape& shape, int r, int ox, int ys0, int width, RunMask& out,
                RunScratch& s) {
  const int k = static_cast<int>(shape.size());
  // Mostly one run per row whose widened runs overlap one another: their union is one run.
  bool have = false, simple = true;
  int lo = 0, hi = 0;
  for (int i = 0; i < k && simple; ++i) {
    const int h = shape[static_cast<std::size_t>(i)], ys = ys0 + i - r;
    if (h < 0 || ys < 0 || ys >= src.height()) continue;
    const int n = src.row_runs(ys);
    if (n == 0) continue;
    if (n > 1) {
      simple = false;
      break;
    }
    const int a = src.begin(ys)->x0 - ox - h, b = src.begin(ys)->x1 - ox + h;
    if (!have) {
      lo = a, hi = b, have = true;
    } else if (a <= hi && b >= lo) {
      lo = std::min(lo, a), hi = std::max(hi, b);
    } else {
      simple = false;
    }
  }
  if (simple) {
    if (have) emit(out, lo, hi, width);
    return;
  }
  // Otherwise every widened run, sorted, and the overlapping or touching ones joined.
  s.a.clear();
  for (int i = 0; i < k; ++i) {
    const int h = shape[static_cast<std::size_t>(i)], ys = ys0 + i - r;
    if (h < 0 || ys < 0 || ys >= src.height()) continue;
    for (const Run* q = src.begin(ys); q != src.end(ys); ++q) RunMask::push(s.a, q->x0 - ox - h, q->x1 - ox + h);
  }
  std::sort(s.a.begin(), s.a.end(), [](const Run& p, const Run& q) { return p.x0 < q.x0; });
  Run cur = s.a.front();
  for (std::size_t j = 1; j < s.a.size(); ++j) {
    if (s.a[j].x0 <= cur.x1) {
      cur.x1 = std::max(cur.x1, s.a[j].x1);
    } else {
      emit(out, cur.x0, cur.x1, width);
      cur = s.a[j];
    }
  }
  emit(out, cur.x0, cur.x1, width);
}

// One row of an erosion: the intersection of src's rows y + oy + i - r, each run narrowed
// by the row's half-width; beyond src's frame everything is set.
void erode_row(const RunMask& src, const RowShape& shape, int r, int ox, int ys0, int width, RunMask& out,
               RunScratch& s) {
  const int k = static_cast<int>(shape.size());
  const int sw = src.width();
  // The intersection so far: one run [lo, hi) while `single`, else s.a.
  bool single = true;
  int lo = -kFar, hi = kFar;
  auto narrowed = [&](const Run& q, int h) {
    return Run{q.x0 == 0 ? -kFar : q.x0 - ox + h, q.x1 == sw ? kFar : q.x1 - ox - h};
  };
  for (int i = 0; i < k; ++i) {
    const int h = shape[static_cast<std::size_t>(i)], ys = ys0 + i - r;
    if (h < 0 || ys < 0 || ys >= src.height()) continue;
    const int n = src.row_runs(ys);
    if (n == 0) return;  // nothing survives
    if (single && n == 1) {
      const Run q = narrowed(*src.begin(ys), h);
      lo = std::max(lo, q.x0);
      hi = std::min(hi, q.x1);
      if (lo >= hi) return;
      continue;
    }
    if (single) {
      s.a.assign(1, Run{lo, hi});
      single = false;
    }
    // s.a intersected with the row's narrowed runs, into s.b.
    s.b.clear();
    std::size_t j = 0;
    for (const Run* p = src.begin(ys); p != src.end(ys) && j < s.a.size(); ++p) {
      const Run q = narrowed(*p, h);
      if (q.x0 >= q.x1) continue;
      while (j < s.a.size() && s.a[j].x1 <= q.x0) ++j;
      for (std::size_t t = j; t < s.a.size() && s.a[t].x0 < q.x1; ++t) {
        const int a = std::max(s.a[t].x0, q.x0), b = std::min(s.a[t].x1, q.x1);
        if (a < b) RunMask::push(s.b, a, b);
      }
    }
    s.a.swap(s.b);
    if (s.a.empty()) return;
  }
  if (single) {
    emit(out, lo, hi, width);
  } else {
    for (const Run& q : s.a) emit(out, q.x0, q.x1, width);
  }
}

}  // namespace

void morph(const RunMask& src, const RowShape& shape, bool erode, int ox, int oy, int width, int height, RunMask& out,
           RunScratch& s) {
  if (shape.empty() || shape.size() % 2 == 0) throw InputError("runs: expected a shape of an odd number of rows");
  const int r = static_cast<int>(shape.size()) / 2, k = 2 * r + 1;
  out.reset(width, height);
  // Output row y takes src's rows y + oy - r .. y + oy + r: entries y .. y + 2 r of the
  // per-row tables below. A row of one run (or none, or beyond the frame) is its bounds
  // lo, hi (shifted into the output's frame; lo >= hi when empty; everything beyond the
  // frame in an erosion). Where a window has no row of several runs, an erosion is one
  // run: the largest lo + half, the smallest hi - half; so is a dilation (the smallest
  // lo - half, the largest hi + half) when each of its rows overlaps the next (`broken`
  // counts the rows that do not, and those followed by an empty row with more non-empty
  // rows further on). Other windows go through the run lists.
  const int n = height + 2 * r;
  s.lo.resize(static_cast<std::size_t>(n));
  s.hi.resize(static_cast<std::size_t>(n));
  s.multi.assign(static_cast<std::size_t>(n) + 1, 0);
  s.broken.assign(static_cast<std::size_t>(n) + 1, 0);
  int last = -1;  // the last table entry of a non-empty row
  for (int t = 0; t < n; ++t) {
    const int j = oy - r + t;
    int lo = kFar, hi = -kFar, runs = 0;
    if (j < 0 || j >= src.height()) {
      if (erode) lo = -kFar, hi = kFar;
    } else if ((runs = src.row_runs(j)) == 1) {
      const Run& q = *src.begin(j);
      lo = erode && q.x0 == 0 ? -kFar : q.x0 - ox;
      hi = erode && q.x1 == src.width() ? kFar : q.x1 - ox;
    }
    s.lo[static_cast<std::size_t>(t)] = lo;
    s.hi[static_cast<std::size_t>(t)] = hi;
    s.multi[static_cast<std::size_t>(t) + 1] = s.multi[static_cast<std::size_t>(t)] + (runs > 1);
    if (runs > 0) last = t;
  }
  if (!erode) {
    for (int t = 0; t + 1 < n; ++t) {
      const std::size_t u = static_cast<std::size_t>(t);
      const bool here = s.lo[u] < s.hi[u] || s.multi[u + 1] > s.multi[u];
      const bool next = s.lo[u + 1] < s.hi[u + 1] || s.multi[u + 2] > s.multi[u + 1];
      const bool broken =
          here && (next ? std::max(s.lo[u], s.lo[u + 1]) > std::min(s.hi[u], s.hi[u + 1]) : t + 1 < last);
      s.broken[u + 1] = s.broken[u] + broken;
    }
  }
  s.half.resize(static_cast<std::size_t>(k));
  int i0 = k, i1 = -1;           // the shape's first and last row
  for (int i = 0; i < k; ++i) {  // a row not in the shape: a half-width that never wins, whatever its row
    const int h = shape[static_cast<std::size_t>(i)];
    s.half[static_cast<std::size_t>(i)] = h >= 0 ? h : -2 * kFar;
    if (h >= 0) i0 = std::min(i0, i), i1 = i;
  }
  // A dilation's rows overlapping in turn make one run only if the shape has no gap.
  bool gapless = true;
  for (int i = i0; i <= i1; ++i) gapless = gapless && shape[static_cast<std::size_t>(i)] >= 0;
  // The one-run bounds of every output row at once, a shape row at a time (a loop over
  // the output rows the compiler vectorises); rows that are not simple are redone below.
  s.x0.assign(static_cast<std::size_t>(height), erode ? -kFar : kFar);
  s.x1.assign(static_cast<std::size_t>(height), erode ? kFar : -kFar);
  int* x0 = s.x0.data();
  int* x1 = s.x1.data();
  for (int i = 0; i < k; ++i) {
    const int h = s.half[static_cast<std::size_t>(i)];
    const int* lo = s.lo.data() + i;
    const int* hi = s.hi.data() + i;
    if (erode) {
      for (int y = 0; y < height; ++y) {
        x0[y] = std::max(x0[y], lo[y] + h);
        x1[y] = std::min(x1[y], hi[y] - h);
      }
    } else {
      for (int y = 0; y < height; ++y) {
        x0[y] = std::min(x0[y], lo[y] - h);
        x1[y] = std::max(x1[y], hi[y] + h);
      }
    }
  }
  for (int y = 0; y < height; ++y) {
    const std::size_t a = static_cast<std::size_t>(y), b = a + static_cast<std::size_t>(k);
    const std::size_t c = a + static_cast<std::size_t>(std::max(i0, 0)),
                      d = a + static_cast<std::size_t>(std::max(i1, 0));
    const bool simple = s.multi[b] == s.multi[a] && (erode || (gapless && s.broken[d] == s.broken[c]));
    if (simple) {
      if (x0[y] < x1[y]) emit(out, x0[y], x1[y], width);
    } else if (erode) {
      erode_row(src, shape, r, ox, y + oy, width, out, s);
    } else {
      dilate_row(src, shape, r, ox, y + oy, width, out, s);
    }
    out.end_row();
  }
}

int GreyRange::next(int x, int end, bool want) const {
#if CV_SIMD128
  const cv::v_uint8x16 vlo = cv::v_setall_u8(lo), vr = cv::v_setall_u8(range);
  for (; x + 16 <= end; x += 16) {
    const unsigned bits =
        static_cast<unsigned>(cv::v_signmask(cv::v_sub_wrap(cv::v_load(row + x), vlo) <= vr)) ^ (want ? 0u : 0xFFFFu);
    if (bits) return x + __builtin_ctz(bits);
  }
#endif
  for (; x < end; ++x)
    if (in(x) == want) return x;
  return end;
}

int GreyRange::start_of(int x) const {
#if CV_SIMD128
  const cv::v_uint8x16 vlo = cv::v_setall_u8(lo), vr = cv::v_setall_u8(range);
  while (x >= 16) {  // pixels x - 16 .. x - 1
    const unsigned out =
        ~static_cast<unsigned>(cv::v_signmask(cv::v_sub_wrap(cv::v_load(row + x - 16), vlo) <= vr)) & 0xFFFFu;
    if (out) return x - 16 + (31 - __builtin_clz(out)) + 1;
    x -= 16;
  }
#endif
  while (x > 0 && in(x - 1)) --x;
  return x;
}

bool flood_fill(const cv::Mat& grey, cv::Point seed, int lo, int hi, int connectivity, RunMask& out, cv::Rect& box,
                FloodScratch& s) {
  if (grey.type() != CV_8UC1 || grey.empty()) throw InputError("flood fill: expected an 8-bit grey image");
  const int W = grey.cols, H = grey.rows;
  const int reach = connectivity == 8 ? 1 : 0;  // how far past a run its neighbours may start
  lo = std::clamp(lo, 0, 255);
  hi = std::clamp(hi, 0, 255);
  if (static_cast<int>(s.rows.size()) < H) s.rows.resize(static_cast<std::size_t>(H));
  s.stack.clear();
  int y_lo = seed.y, y_hi = seed.y, x_lo = W, x_hi = -1;
  bool inside = true;  // no run on the image's border so far
  auto scan_of = [&](int y) {
    return GreyRange{grey.ptr<unsigned char>(y), static_cast<unsigned char>(lo), static_cast<unsigned char>(hi - lo)};
  };
  // A new run: recorded in its row (kept in increasing x) and queued.
  auto add = [&](int y, int x0, int x1) {
    std::vector<Run>& row = s.rows[static_cast<std::size_t>(y)];
    auto at = std::lower_bound(row.begin(), row.end(), x0, [](const Run& a, int v) { return a.x0 < v; });
    at = row.emplace(at);
    at->x0 = x0;
    at->x1 = x1;
    FloodScratch::Span& q = s.stack.emplace_back();
    q.y = y, q.x0 = x0, q.x1 = x1;
    y_lo = std::min(y_lo, y), y_hi = std::max(y_hi, y);
    x_lo = std::min(x_lo, x0), x_hi = std::max(x_hi, x1 - 1);
    if (x0 == 0 || x1 == W || y == 0 || y == H - 1) inside = false;
  };
  {
    const GreyRange sc = scan_of(seed.y);
    if (hi >= lo && sc.in(seed.x)) add(seed.y, sc.start_of(seed.x), sc.next(seed.x, W, false));
  }
  while (!s.stack.empty() && inside) {
    const FloodScratch::Span p = s.stack.back();
    s.stack.pop_back();
    for (const int y : {p.y - 1, p.y + 1}) {
      if (y < 0 || y >= H) continue;
      const GreyRange sc = scan_of(y);
      const std::vector<Run>& row = s.rows[static_cast<std::size_t>(y)];
      const int a = std::max(p.x0 - reach, 0), b = std::min(p.x1 + reach, W);
      // The runs of row y reaching into [a, b): each either found before (skipped whole)
      // or new (its pixels left of a only for the first).
      auto known = std::lower_bound(row.begin(), row.end(), a, [](const Run& q, int v) { return q.x1 <= v; });
      int x = a;
      while (x < b && inside) {
        if (known != row.end() && known->x0 <= x) {
          x = known->x1;
          ++known;
          continue;
        }
        const int stop = known != row.end() ? std::min(b, known->x0) : b;
        x = sc.next(x, stop, true);
        if (x >= stop) continue;
        const int x0 = x == a ? sc.start_of(x) : x, x1 = sc.next(x, W, false);
        add(y, x0, x1);  // invalidates `known`: found again below
        x = x1;
        known = std::lower_bound(s.rows[static_cast<std::size_t>(y)].begin(), s.rows[static_cast<std::size_t>(y)].end(),
                                 x, [](const Run& q, int v) { return q.x1 <= v; });
      }
    }
  }
  // The rows as a mask of the image's frame; the rows' lists emptied for the next fill.
  out.reset(W, H);
  for (int y = 0; y < H; ++y) {
    if (y >= y_lo && y <= y_hi) {
      std::vector<Run>& row = s.rows[static_cast<std::size_t>(y)];
      for (const Run& q : row) out.add_run(q.x0, q.x1);
      row.clear();
    }
    out.end_row();
  }
  box = x_hi >= 0 ? cv::Rect(x_lo, y_lo, x_hi - x_lo + 1, y_hi - y_lo + 1) : cv::Rect();
  return inside;
}

void keep_component(RunMask& m, int x, int y, RunScratch& s) {
  if (!m.test(x, y)) return;
  const int h = m.height();
  const Run* base = m.begin(0);
  const std::size_t n = m.total_runs();
  s.row_of.resize(n);
  for (int yy = 0; yy < h; ++yy)
    for (const Run* p = m.begin(yy); p != m.end(yy); ++p) s.row_of[static_cast<std::size_t>(p - base)] = yy;
  s.flag.assign(n, 0);
  s.stack.clear();
  for (const Run* p = m.begin(y); p != m.end(y); ++p)
    if (p->x0 <= x && x < p->x1) {
      s.flag[static_cast<std::size_t>(p - base)] = 1;
      s.stack.push_back(static_cast<int>(p - base));
    }
  std::size_t kept = 0;
  while (!s.stack.empty()) {
    const int j = s.stack.back();
    s.stack.pop_back();
    ++kept;
    const Run q = base[j];
    const int ry = s.row_of[static_cast<std::size_t>(j)];
    for (const int ny : {ry - 1, ry + 1}) {
      if (ny < 0 || ny >= h) continue;
      // 8-connected: a run of the next row reaching at least column x0 - 1 and starting at
      // or before x1 (one column right of q's last pixel).
      const Run* p = std::lower_bound(m.begin(ny), m.end(ny), q.x0, [](const Run& a, int v) { return a.x1 < v; });
      for (; p != m.end(ny) && p->x0 <= q.x1; ++p) {
        const std::size_t i = static_cast<std::size_t>(p - base);
        if (!s.flag[i]) {
          s.flag[i] = 1;
          s.stack.push_back(static_cast<int>(i));
        }
      }
    }
  }
  if (kept == n) return;  // one part: nothing to drop
  s.tmp.reset(m.width(), h);
  for (int yy = 0; yy < h; ++yy) {
    for (const Run* p = m.begin(yy); p != m.end(yy); ++p)
      if (s.flag[static_cast<std::size_t>(p - base)]) s.tmp.add_run(p->x0, p->x1);
    s.tmp.end_row();
  }
  m.swap(s.tmp);
}

void fill_holes(RunMask& m, RunScratch& s) {
  const int w = m.width(), h = m.height();
  // A hole lies between two runs of a row: none without such a gap.
  bool gaps = false;
  for (int y = 1; y + 1 < h && !gaps; ++y) gaps = m.row_runs(y) > 1;
  if (!gaps) return;
  // The unset runs (gaps) of every row, those on the frame's edge marked as outside.
  s.a.clear();
  s.start.assign(1, 0);
  s.row_of.clear();
  s.flag.clear();
  s.stack.clear();
  for (int y = 0; y < h; ++y) {
    int x = 0;
    auto gap = [&](int x0, int x1) {
      const bool outside = y == 0 || y == h - 1 || x0 == 0 || x1 == w;
      if (outside) s.stack.push_back(static_cast<int>(s.a.size()));
      RunMask::push(s.a, x0, x1);
      s.row_of.push_back(y);
      s.flag.push_back(outside ? 1 : 0);
    };
    for (const Run* p = m.begin(y); p != m.end(y); ++p) {
      if (p->x0 > x) gap(x, p->x0);
      x = p->x1;
    }
    if (x < w) gap(x, w);
    s.start.push_back(static_cast<int>(s.a.size()));
  }
  // Outside gaps reach the gaps of the next rows that share a column with them (4-connected).
  while (!s.stack.empty()) {
    const int j = s.stack.back();
    s.stack.pop_back();
    const Run g = s.a[static_cast<std::size_t>(j)];
    const int gy = s.row_of[static_cast<std::size_t>(j)];
    for (const int ny : {gy - 1, gy + 1}) {
      if (ny < 0 || ny >= h) continue;
      const Run* b = s.a.data() + s.start[static_cast<std::size_t>(ny)];
      const Run* e = s.a.data() + s.start[static_cast<std::size_t>(ny) + 1];
      const Run* p = std::lower_bound(b, e, g.x0, [](const Run& a, int v) { return a.x1 <= v; });
      for (; p != e && p->x0 < g.x1; ++p) {
        const std::size_t i = static_cast<std::size_t>(p - s.a.data());
        if (!s.flag[i]) {
          s.flag[i] = 1;
          s.stack.push_back(static_cast<int>(i));
        }
      }
    }
  }
  // The rows again, each hole joining the runs either side of it.
  s.tmp.reset(w, h);
  for (int y = 0; y < h; ++y) {
    std::size_t g = static_cast<std::size_t>(s.start[static_cast<std::size_t>(y)]);
    const std::size_t ge = static_cast<std::size_t>(s.start[static_cast<std::size_t>(y) + 1]);
    for (const Run* p = m.begin(y); p != m.end(y); ++p) {
      for (; g < ge && s.a[g].x1 <= p->x0; ++g)
        if (!s.flag[g]) s.tmp.add_run(s.a[g].x0, s.a[g].x1);
      s.tmp.add_run(p->x0, p->x1);
    }
    s.tmp.end_row();
  }
  m.swap(s.tmp);
}

}  // namespace vgrasp
