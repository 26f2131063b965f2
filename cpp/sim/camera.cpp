#include "sim/camera.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <string>
#include <utility>

#include "core/errors.h"
#include "core/rng.h"

namespace vgrasp {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

std::string num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

void require(bool ok, const std::string& key, const std::string& what) {
  if (!ok) throw InputError("camera." + key + ": " + what);
}

/// The settings that shape the camera model.
void check_model_settings(const CameraConfig& c) {
  require(c.width >= 8 && c.width <= 16384 && c.height >= 8 && c.height <= 16384, "width",
          "expected an image of 8..16384 px a side, got " + std::to_string(c.width) + "x" + std::to_string(c.height));
  require(std::isfinite(c.distance_mm) && c.distance_mm > 0, "distance_mm",
          "expected a positive distance, got " + num(c.distance_mm));
  require(std::isfinite(c.distance_jitter_mm) && c.distance_jitter_mm >= 0 && c.distance_jitter_mm < c.distance_mm,
          "distance_jitter_mm", "expected 0 <= jitter < distance_mm, got " + num(c.distance_jitter_mm));
  require(std::isfinite(c.focal_px) && c.focal_px > 0, "focal_px",
          "expected a positive focal length, got " + num(c.focal_px));
  require(std::isfinite(c.focal_jitter) && c.focal_jitter >= 0 && c.focal_jitter < 1, "focal_jitter",
          "expected a relative jitter in [0, 1), got " + num(c.focal_jitter));
  require(std::isfinite(c.principal_jitter_px) && c.principal_jitter_px >= 0, "principal_jitter_px",
          "expected a non-negative jitter, got " + num(c.principal_jitter_px));
  require(std::isfinite(c.tilt_max_deg) && c.tilt_max_deg >= 0 && c.tilt_max_deg < 60, "tilt_max_deg",
          "expected 0 <= tilt < 60 degrees, got " + num(c.tilt_max_deg));
  require(std::isfinite(c.yaw_max_deg) && c.yaw_max_deg >= 0 && c.yaw_max_deg <= 180, "yaw_max_deg",
          "expected 0..180 degrees, got " + num(c.yaw_max_deg));
  require(std::isfinite(c.shift_max_mm) && c.shift_max_mm >= 0, "shift_max_mm",
          "expected a non-negative shift, got " + num(c.shift_max_mm));
  require(std::isfinite(c.mirror_probability) && c.mirror_probability >= 0 && c.mirror_probability <= 1,
          "mirror_probability", "expected a probability 0..1, got " + num(c.mirror_probability));
  require(std::isfinite(c.distortion_max) && c.distortion_max >= 0 && c.distortion_max <= 0.2, "distortion_max",
          "expected 0..0.2 (a fraction of the corner's radius), got " + num(c.distortion_max));
}

/// The settings that shape the rendering.
void check_render_settings(const CameraConfig& c) {
  require(std::isfinite(c.blur_sigma_px) && c.blur_sigma_px >= 0 && c.blur_sigma_px <= 20, "blur_sigma_px",
          "expected 0..20 px, got " + num(c.blur_sigma_px));
  require(std::isfinite(c.noise_sigma) && c.noise_sigma >= 0 && c.noise_sigma <= 255, "noise_sigma",
          "expected 0..255 grey levels, got " + num(c.noise_sigma));
  const std::pair<const char*, double> levels[] = {{"object_level", c.object_level},
                                                   {"background_level", c.background_level},
                                                   {"fingertip_level", c.fingertip_level},
                                                   {"led_level", c.led_level}};
  for (const auto& [key, v] : levels)
    require(std::isfinite(v) && v >= 0 && v <= 255, key, "expected 0..255 grey levels, got " + num(v));
  require(std::isfinite(c.led_radius_mm) && c.led_radius_mm > 0, "led_radius_mm",
          "expected a positive radius, got " + num(c.led_radius_mm));
  require(std::isfinite(c.link_level) && c.link_level >= 0 && c.link_level <= 255, "link_level",
          "expected 0..255 grey levels, got " + num(c.link_level));
  require(std::isfinite(c.vignette) && c.vignette >= 0 && c.vignette < 1, "vignette",
          "expected a fraction 0..1, got " + num(c.vignette));
  require(std::isfinite(c.light_gradient_max) && c.light_gradient_max >= 0 && c.light_gradient_max < 1,
          "light_gradient_max", "expected a fraction 0..1, got " + num(c.light_gradient_max));
  require(std::isfinite(c.flicker) && c.flicker >= 0 && c.flicker < 1, "flicker",
          "expected a fraction 0..1, got " + num(c.flicker));
  require(std::isfinite(c.led_bloom_px) && c.led_bloom_px >= 0 && c.led_bloom_px <= 20, "led_bloom_px",
          "expected 0..20 px, got " + num(c.led_bloom_px));
  require(std::isfinite(c.led_bloom_gain) && c.led_bloom_gain >= 0 && c.led_bloom_gain <= 4, "led_bloom_gain",
          "expected 0..4, got " + num(c.led_bloom_gain));
}

/// splitmix64 finaliser: a well-mixed 64-bit value of (seed, frame).
std::uint64_t mix(std::uint64_t seed, std::uint64_t frame) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (frame + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return z == 0 ? 1 : z;  // cv::RNG treats a zero state specially
}

// ---------------------------------------------------------------------------------------
// Polygon rasteriser with exact area coverage.
//
// In "cell" coordinates (image coordinates + 1/2) pixel (i, j) is the unit square
// [i, i+1) x [j, j+1). The coverage of a pixel by a closed polygon equals, up to sign, the
// sum over the polygon's edges of the signed area between each edge and the line x = +inf
// inside that pixel's square (the areas of the parts outside the polygon cancel). Each
// edge is cut at the integer rows and columns it crosses; a piece inside cell (k, j) that
// descends by d (signed by the edge's direction) with mean abscissa xm covers the area
// d (k + 1 - xm) of its own cell and d of every cell to its right. Storing the first term
// at column k and the difference at column k + 1 turns the "every cell to its right" into a
// running sum along the row, so the cost is one accumulation per piece plus one pass over
// the polygon's bounding box.
// ---------------------------------------------------------------------------------------

class Rasteriser {
 public:
  Rasteriser(cv::Mat& img, std::vector<float>& acc) : img_(img), acc_(acc) {}

  /// Blends `level` into the image with the polygon's coverage as opacity; with `light`
  /// (CV_32F, the image's size), the level is lit by light(r, c) * scale.
  void paint(const std::vector<Vec2>& poly, float level, const cv::Mat* light = nullptr, float scale = 1.0f) {
    if (poly.size() < 3) return;
    // Not finite, or so far out (a point next to the camera's plane) that the cell
    // indices would overflow: not drawn.
    for (const Vec2& p : poly)
      if (!(std::abs(p.x()) < 1e6 && std::abs(p.y()) < 1e6)) return;
    const int W = img_.cols, H = img_.rows;
    double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
    for (const Vec2& p : poly) {
      x0 = std::min(x0, p.x() + 0.5), x1 = std::max(x1, p.x() + 0.5);
      y0 = std::min(y0, p.y() + 0.5), y1 = std::max(y1, p.y() + 0.5);
    }
    if (!(x1 > 0 && y1 > 0 && x0 < W && y0 < H)) return;  // entirely outside (or not finite)
    row0_ = std::max(0, static_cast<int>(std::floor(y0)));
    const int row1 = std::min(H - 1, static_cast<int>(std::floor(y1)));
    const int col0 = std::max(0, static_cast<int>(std::floor(x0)));
    const int col1 = std::min(W - 1, static_cast<int>(std::floor(x1)));
    stride_ = W + 1;
    width_ = W;
    acc_.assign(static_cast<std::size_t>(row1 - row0_ + 1) * stride_, 0.0f);
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const Vec2& p = poly[i];
      const Vec2& q = poly[i + 1 == poly.size() ? 0 : i + 1];
      edge(p.x() + 0.5, p.y() + 0.5, q.x() + 0.5, q.y() + 0.5, row1);
    }
    for (int r = row0_; r <= row1; ++r) {
      const float* a = &acc_[static_cast<std::size_t>(r - row0_) * stride_];
      float* px = img_.ptr<float>(r);
      float cover = 0.0f;
      if (light) {
        const float* g = light->ptr<float>(r);
        const float lit = level * scale;
        for (int c = col0; c <= col1; ++c) {
          cover += a[c];
          const float alpha = std::min(std::abs(cover), 1.0f);
          px[c] += alpha * (lit * g[c] - px[c]);
        }
        continue;
      }
      for (int c = col0; c <= col1; ++c) {
        cover += a[c];
        const float alpha = std::min(std::abs(cover), 1.0f);
        px[c] += alpha * (level - px[c]);
      }
    }
  }

 private:
  // One edge from (ax, ay) to (bx, by), cell coordinates, clipped to rows row0_..row1.
  void edge(double ax, double ay, double bx, double by, int row1) {
    if (ay == by) return;  // horizontal edges cover nothing
    double dir = 1.0;
    if (ay > by) {
      std::swap(ax, bx), std::swap(ay, by);
      dir = -1.0;
    }
    const double slope = (bx - ax) / (by - ay);  // dx / dy
    const int r_first = std::max(row0_, static_cast<int>(std::floor(ay)));
    const int r_last = std::min(row1, static_cast<int>(std::ceil(by)) - 1);
    for (int r = r_first; r <= r_last; ++r) {
      const double yt = std::max(ay, static_cast<double>(r)), yb = std::min(by, r + 1.0);
      if (yb <= yt) continue;
      const double xt = ax + (yt - ay) * slope, xb = ax + (yb - ay) * slope;
      row_piece(r, std::min(xt, xb), std::max(xt, xb), dir * (yb - yt));
    }
  }

  // The part of an edge inside row r: it spans [xl, xr] and descends by d.
  void row_piece(int r, double xl, double xr, double d) {
    float* a = &acc_[static_cast<std::size_t>(r - row0_) * stride_];
    const int kl = static_cast<int>(std::floor(xl)), kr = static_cast<int>(std::floor(xr));
    if (kl == kr) {  // within one column (the common case)
      add(a, kl, d, 0.5 * (xl + xr));
      return;
    }
    const double per_x = d / (xr - xl);
    // Everything left of the image covers every visible cell of the row.
    if (xl < 0) a[0] += static_cast<float>(per_x * (std::min(xr, 0.0) - xl));
    const int k_end = std::min(kr, width_ - 1);
    for (int k = std::max(kl, 0); k <= k_end; ++k) {
      const double pl = std::max(xl, static_cast<double>(k)), pr = std::min(xr, k + 1.0);
      if (pr > pl) add(a, k, per_x * (pr - pl), 0.5 * (pl + pr));
    }
  }

  void add(float* a, int k, double d, double xm) const {
    if (k >= width_) return;  // right of the image: covers no visible cell
    if (k < 0) {
      a[0] += static_cast<float>(d);
      return;
    }
    const double own = d * (k + 1 - xm);
    a[k] += static_cast<float>(own);
    a[k + 1] += static_cast<float>(d - own);
  }

  cv::Mat& img_;
  std::vector<float>& acc_;
  int row0_ = 0, stride_ = 0, width_ = 0;
};

/// A disc as a regular polygon with the disc's area (so the rendered area is unbiased).
void disc_polygon(const Vec2& c, double r, std::vector<Vec2>& out) {
  const int n = std::clamp(static_cast<int>(std::ceil(2.0 * kPi * r / 1.5)), 16, 256);
  const double step = 2.0 * kPi / n;
  const double r_eq = r * std::sqrt(step / std::sin(step));  // n-gon area = disc area
  out.clear();
  for (int k = 0; k < n; ++k) out.emplace_back(c.x() + r_eq * std::cos(k * step), c.y() + r_eq * std::sin(k * step));
}

/// A link's silhouette: the hull of two discs (centres a, b; radii ra, rb) as one polygon,
/// each end a half circle (the tangents of the taper are taken perpendicular to a -> b,
/// which is exact for equal radii and off by well under a pixel for a link's taper).
void capsule_polygon(const Vec2& a, double ra, const Vec2& b, double rb, std::vector<Vec2>& out) {
  const Vec2 d = b - a;
  const double len = d.norm();
  if (len < 1e-9) {
    disc_polygon(a, std::max(ra, rb), out);
    return;
  }
  const double phi = std::atan2(d.y(), d.x());
  const int n = std::clamp(static_cast<int>(std::ceil(kPi * std::max(ra, rb) / 1.5)), 8, 128);
  out.clear();
  for (int k = 0; k <= n; ++k) {  // around b, from +normal through +d to -normal
    const double t = phi + 0.5 * kPi - kPi * k / n;
    out.emplace_back(b.x() + rb * std::cos(t), b.y() + rb * std::sin(t));
  }
  for (int k = 0; k <= n; ++k) {  // around a, from -normal through -d to +normal
    const double t = phi - 0.5 * kPi - kPi * k / n;
    out.emplace_back(a.x() + ra * std::cos(t), a.y() + ra * std::sin(t));
  }
}

/// k1 that puts a radial distortion of `fraction` at the image corner of a model.
double k1_for_corner(const CameraModel& m, double fraction) {
  const double rx = 0.5 * m.width / std::abs(m.fx), ry = 0.5 * m.height / std::abs(m.fy);
  return fraction / (rx * rx + ry * ry);
}

}  // namespace

// ---------------------------------------------------------------------------------------
// CameraModel
// ---------------------------------------------------------------------------------------

std::optional<Vec2> CameraModel::project(const Eigen::Vector3d& world_mm) const noexcept {
  const Eigen::Vector3d c = R * world_mm + t;
  if (!(c.z() > 1e-6)) return std::nullopt;
  const double x = c.x() / c.z(), y = c.y() / c.z();
  if (k1 == 0.0) return Vec2(fx * x + cx, fy * y + cy);
  const double r2 = x * x + y * y;
  // Barrel distortion folds back beyond the radius where r (1 + k1 r^2) stops growing.
  if (k1 < 0.0 && !(r2 < -1.0 / (3.0 * k1))) return std::nullopt;
  const double s = 1.0 + k1 * r2;
  return Vec2(fx * x * s + cx, fy * y * s + cy);
}

std::optional<Eigen::Matrix2d> CameraModel::plane_jacobian(const Eigen::Vector3d& world_mm) const noexcept {
  const Eigen::Vector3d c = R * world_mm + t;
  if (!(c.z() > 1e-6)) return std::nullopt;
  const double x = c.x() / c.z(), y = c.y() / c.z(), r2 = x * x + y * y;
  if (k1 < 0.0 && !(r2 < -1.0 / (3.0 * k1))) return std::nullopt;
  // d(distorted) / d(x, y): s I + 2 k1 (x, y)^T (x, y), with s = 1 + k1 r^2.
  const double s = 1.0 + k1 * r2;
  Eigen::Matrix2d D;
  D << s + 2 * k1 * x * x, 2 * k1 * x * y, 2 * k1 * x * y, s + 2 * k1 * y * y;
  Eigen::Matrix2d N;             // d(x, y) / d(world x, world y), the point moving in its horizontal plane
  for (int k = 0; k < 2; ++k) {  // moving along world x (k = 0) or y (k = 1) moves c by R.col(k)
    const Eigen::Vector3d dc = R.col(k);
    N(0, k) = (dc.x() * c.z() - c.x() * dc.z()) / (c.z() * c.z());
    N(1, k) = (dc.y() * c.z() - c.y() * dc.z()) / (c.z() * c.z());
  }
  return Eigen::DiagonalMatrix<double, 2>(fx, fy) * D * N;
}

CameraModel CameraModel::nominal(const CameraConfig& cfg) {
  check_model_settings(cfg);
  CameraModel m;
  m.width = cfg.width;
  m.height = cfg.height;
  m.fx = m.fy = cfg.focal_px;
  m.cx = 0.5 * (cfg.width - 1);
  m.cy = 0.5 * (cfg.height - 1);
  m.R.setIdentity();
  m.t = Eigen::Vector3d(0.0, 0.0, cfg.distance_mm);  // -R * (0, 0, -distance)
  m.mount.distance_mm = cfg.distance_mm;
  return m;
}

CameraModel CameraModel::random(const CameraConfig& cfg, std::uint64_t seed) {
  check_model_settings(cfg);
  Rng rng(seed);
  const auto sym = [&rng](double half) { return half * (2.0 * rng.uniform() - 1.0); };  // uniform in [-half, half)
  CameraModel m;
  m.width = cfg.width;
  m.height = cfg.height;
  const double distance = cfg.distance_mm + sym(cfg.distance_jitter_mm);
  m.fx = m.fy = cfg.focal_px * (1.0 + sym(cfg.focal_jitter));
  m.cx = 0.5 * (cfg.width - 1) + sym(cfg.principal_jitter_px);
  m.cy = 0.5 * (cfg.height - 1) + sym(cfg.principal_jitter_px);
  // Optical axis uniform over the cone of half-angle tilt_max about the vertical.
  const double cos_max = std::cos(cfg.tilt_max_deg * kDeg);
  const double tilt = std::acos(1.0 - rng.uniform() * (1.0 - cos_max));
  const double toward = 2.0 * kPi * rng.uniform();  // direction the axis leans to
  const double yaw = sym(cfg.yaw_max_deg * kDeg);
  const Vec2 aim(sym(cfg.shift_max_mm), sym(cfg.shift_max_mm));
  // camera -> world: yaw about the camera's own axis, then tilt that axis toward `toward`
  // (a rotation about the horizontal axis perpendicular to it takes +z to
  // (cos(toward) sin(tilt), sin(toward) sin(tilt), cos(tilt))).
  const Eigen::Vector3d hinge(-std::sin(toward), std::cos(toward), 0.0);
  const Eigen::Matrix3d cam_to_world =
      (Eigen::AngleAxisd(tilt, hinge) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())).toRotationMatrix();
  // The optical centre lies `distance` below the aim point along the axis, so the aim
  // point images at the principal point whatever the tilt.
  const Eigen::Vector3d centre = Eigen::Vector3d(aim.x(), aim.y(), 0.0) - distance * cam_to_world.col(2);
  m.R = cam_to_world.transpose();
  // Draws added after the original ones, so a seed gives the same pose as before.
  const bool mirror_draw = rng.uniform() < cfg.mirror_probability;
  const double distortion = sym(cfg.distortion_max);
  const bool mirrored = cfg.mirror || mirror_draw;
  if (mirrored) m.R.row(0) *= -1.0;  // a mirror in the optical path flips the image's x
  m.t = -m.R * centre;
  m.k1 = k1_for_corner(m, distortion);
  m.mount = {tilt, toward, yaw, distance, aim, mirrored, distortion};
  return m;
}

// ---------------------------------------------------------------------------------------
// SimCamera
// ---------------------------------------------------------------------------------------

SimCamera::SimCamera(const CameraModel& model, const CameraConfig& cfg, std::uint64_t noise_seed, CameraFaults faults)
    : model_(model), cfg_(cfg), faults_(std::move(faults)), seed_(noise_seed) {
  require(model.width >= 8 && model.width <= 16384 && model.height >= 8 && model.height <= 16384, "width",
          "the model's image must be 8..16384 px a side, got " + std::to_string(model.width) + "x" +
              std::to_string(model.height));
  check_render_settings(cfg);
  require(faults_.hide_led_finger >= -1 && faults_.hide_led_finger <= 3, "faults.hide_led_finger",
          "expected -1 (none) or a finger 0..3, got " + std::to_string(faults_.hide_led_finger));
  require(std::isfinite(faults_.extra_noise_sigma) && faults_.extra_noise_sigma >= 0, "faults.extra_noise_sigma",
          "expected a non-negative sigma, got " + num(faults_.extra_noise_sigma));
  // The light: a linear gradient across the image, drawn per camera from the noise seed
  // (amplitude uniform up to light_gradient_max at the corner's distance, direction
  // uniform), on the table and on every shape; the LEDs shine by themselves.
  const double rmax = 0.5 * std::hypot(double(model.width), double(model.height));
  double grad = 0.0, gdir = 0.0;
  if (cfg.light_gradient_max > 0) {
    Rng rng(mix(noise_seed ^ 0x6C16A7ULL, 0));
    grad = cfg.light_gradient_max * rng.uniform();
    gdir = 2.0 * kPi * rng.uniform();
    light_.create(model.height, model.width, CV_32F);
  }
  // The lit table: brightest at the principal point (the lens's axis), falling off
  // quadratically to 1 - vignette at the image's corner distance.
  background_.create(model.height, model.width, CV_32F);
  const double gx = grad * std::cos(gdir) / rmax, gy = grad * std::sin(gdir) / rmax;
  for (int y = 0; y < model.height; ++y) {
    float* b = background_.ptr<float>(y);
    float* g = light_.empty() ? nullptr : light_.ptr<float>(y);
    const double dy = y - model.cy;
    for (int x = 0; x < model.width; ++x) {
      const double dx = x - model.cx;
      const double lit = 1.0 + gx * dx + gy * dy;
      if (g) g[x] = static_cast<float>(lit);
      b[x] =
          static_cast<float>(cfg.background_level * lit * (1.0 - cfg.vignette * (dx * dx + dy * dy) / (rmax * rmax)));
    }
  }
}

namespace {

// This frame's light: the flicker scales the table and every shape alike.
float frame_flicker(const CameraConfig& cfg, std::uint64_t seed, int frame) {
  if (!(cfg.flicker > 0)) return 1.0f;
  Rng rng(mix(seed ^ 0xF11CE5ULL, static_cast<std::uint64_t>(frame)));
  return static_cast<float>(1.0 + cfg.flicker * (2.0 * rng.uniform() - 1.0));
}

// The footprint, projected vertex by vertex into `out` (vertices behind the camera are
// skipped). Under a distorting lens straight edges image as curves: they are cut into
// pieces of at most 2 mm first. Returns the bottom face's mean height (+inf: no object).
double project_footprint(const CameraModel& model, const std::vector<Eigen::Vector3d>& bottom, std::vector<Vec2>& out) {
  out.clear();
  if (bottom.empty()) return std::numeric_limits<double>::infinity();
  double z_bottom = 0.0;
  for (const Eigen::Vector3d& p : bottom) z_bottom += p.z();
  z_bottom /= static_cast<double>(bottom.size());
  const std::size_t n = bottom.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d& a = bottom[i];
    if (model.k1 == 0.0) {
      if (const auto q = model.project(a)) out.push_back(*q);
      continue;
    }
    const Eigen::Vector3d& b = bottom[i + 1 == n ? 0 : i + 1];
    const int pieces = std::clamp(static_cast<int>(std::ceil((b - a).norm() / 2.0)), 1, 256);
    for (int k = 0; k < pieces; ++k)
      if (const auto q = model.project(a + (b - a) * (static_cast<double>(k) / pieces))) out.push_back(*q);
  }
  return z_bottom;
}

// Paints a scene's shapes in depth order (the fingertips, their LEDs and links, the
// footprint) and keeps where the LEDs it drew without the footprint hiding them are.
class ScenePainter {
 public:
  ScenePainter(Rasteriser& raster, const CameraModel& model, const CameraConfig& cfg, const CameraScene& scene,
               const cv::Mat* light, float flick, const std::vector<Vec2>& footprint, double z_bottom,
               std::vector<Vec2>& scratch)
      : raster_(raster),
        model_(model),
        cfg_(cfg),
        scene_(scene),
        light_(light),
        flick_(flick),
        footprint_(footprint),
        z_bottom_(z_bottom),
        disc_px_(scratch),
        f_mean_(0.5 * (std::abs(model.fx) + std::abs(model.fy))) {}

  // Painter's order by depth (the camera looks up, so lower is nearer): fingertips whose
  // lowest point is above the object's bottom face are behind the footprint. Within a
  // layer, the links come first (they are above their tips), and the LEDs after every
  // disc: an LED is its sphere's lowest point, which no other fingertip at the same height
  // can hide from below. `hidden_led`: the finger whose LED is not drawn (-1: none).
  void paint(int hidden_led) {
    const bool links = cfg_.hand_silhouette && scene_.link_radius_mm > 0;
    for (const bool back : {true, false}) {
      if (links)
        for (int i = 0; i < 4; ++i) draw_links(i, back);
      for (int i = 0; i < 4; ++i)
        if (behind(i) == back) draw_disc(i);
      for (int i = 0; i < 4; ++i)
        if (behind(i) == back && i != hidden_led) draw_led(i, back);
      if (back) paint_lit(footprint_, cfg_.object_level);
    }
  }

  std::array<std::optional<Vec2>, 4> led_px{};  ///< LEDs drawn and not hidden by the footprint
  std::array<double, 4> led_r{};                ///< their radii (px)

 private:
  // A shape under the frame's light (the gradient and the flicker).
  void paint_lit(const std::vector<Vec2>& poly, double level) {
    if (light_ || flick_ != 1.0f) {
      if (light_) {
        raster_.paint(poly, static_cast<float>(level), light_, flick_);
      } else {
        raster_.paint(poly, static_cast<float>(level * flick_));
      }
    } else {
      raster_.paint(poly, static_cast<float>(level));
    }
  }
  // The size in pixels of a length r at a point (the lens's local magnification).
  double radius_px(const Eigen::Vector3d& p, double r) const {
    const Eigen::Vector3d c = model_.R * p + model_.t;
    const double r2 = (c.x() * c.x() + c.y() * c.y()) / (c.z() * c.z());
    return f_mean_ * (1.0 + model_.k1 * r2) * r / c.z();
  }
  // Fingertip i's disc.
  void draw_disc(int i) {
    const Eigen::Vector3d& centre = scene_.fingertips[static_cast<std::size_t>(i)];
    const auto c = model_.project(centre);
    if (!c) return;
    disc_polygon(*c, radius_px(centre, scene_.tip_radius_mm), disc_px_);
    paint_lit(disc_px_, cfg_.fingertip_level);
  }
  // Fingertip i's LED (self-lit), kept unless the footprint in front hides it.
  void draw_led(int i, bool back) {
    const Eigen::Vector3d led = led_point(scene_.fingertips[static_cast<std::size_t>(i)], scene_.tip_radius_mm);
    const auto l = model_.project(led);
    if (!l) return;
    const double r = radius_px(led, cfg_.led_radius_mm);
    disc_polygon(*l, r, disc_px_);
    raster_.paint(disc_px_, static_cast<float>(cfg_.led_level));
    if (!(back && footprint_.size() >= 3 && point_in_polygon(footprint_, *l)))
      led_px[static_cast<std::size_t>(i)] = *l, led_r[static_cast<std::size_t>(i)] = r;
  }
  // Finger i's links in the layer `back`, seen from below: each a capsule's outline.
  void draw_links(int i, bool back) {
    const auto& chain = scene_.finger_chains[static_cast<std::size_t>(i)];
    const double rl = scene_.link_radius_mm;
    for (std::size_t k = 0; k + 1 < chain.size(); ++k) {
      const bool is_back = std::min(chain[k].z(), chain[k + 1].z()) - rl > z_bottom_;
      if (is_back != back) continue;
      const auto a = model_.project(chain[k]), b = model_.project(chain[k + 1]);
      if (!a || !b) continue;
      capsule_polygon(*a, radius_px(chain[k], rl), *b, radius_px(chain[k + 1], rl), disc_px_);
      paint_lit(disc_px_, cfg_.link_level);
    }
  }
  // Whether fingertip i is behind the footprint.
  bool behind(int i) const {
    return scene_.fingertips[static_cast<std::size_t>(i)].z() - scene_.tip_radius_mm > z_bottom_;
  }

  Rasteriser& raster_;
  const CameraModel& model_;
  const CameraConfig& cfg_;
  const CameraScene& scene_;
  const cv::Mat* light_;
  float flick_;
  const std::vector<Vec2>& footprint_;
  double z_bottom_;
  std::vector<Vec2>& disc_px_;
  double f_mean_;
};

// Blooming: an over-exposed LED spills into a halo around its disc, flat on the disc and
// falling off as a Gaussian of led_bloom_px beyond its rim (added light, clipped later).
void add_led_bloom(cv::Mat& work, const CameraConfig& cfg, const std::array<std::optional<Vec2>, 4>& led_px,
                   const std::array<double, 4>& led_r) {
  if (!(cfg.led_bloom_px > 0 && cfg.led_bloom_gain > 0)) return;
  const double sig = cfg.led_bloom_px, peak = cfg.led_bloom_gain * cfg.led_level;
  for (std::size_t i = 0; i < 4; ++i) {
    if (!led_px[i]) continue;
    const Vec2 c = *led_px[i];
    const double reach = led_r[i] + 4.0 * sig;
    const int x0 = std::max(0, static_cast<int>(std::floor(c.x() - reach)));
    const int x1 = std::min(work.cols - 1, static_cast<int>(std::ceil(c.x() + reach)));
    const int y0 = std::max(0, static_cast<int>(std::floor(c.y() - reach)));
    const int y1 = std::min(work.rows - 1, static_cast<int>(std::ceil(c.y() + reach)));
    for (int y = y0; y <= y1; ++y) {
      float* px = work.ptr<float>(y);
      for (int x = x0; x <= x1; ++x) {
        const double d = std::max(0.0, std::hypot(x - c.x(), y - c.y()) - led_r[i]);
        px[x] += static_cast<float>(peak * std::exp(-0.5 * d * d / (sig * sig)));
      }
    }
  }
}

}  // namespace

std::optional<cv::Mat> SimCamera::render(const CameraScene& scene) {
  const int frame = frame_++;
  if (std::find(faults_.drop_frames.begin(), faults_.drop_frames.end(), frame) != faults_.drop_frames.end())
    return std::nullopt;
  if (!(std::isfinite(scene.tip_radius_mm) && scene.tip_radius_mm > 0))
    throw InputError("camera scene: tip_radius_mm must be positive, got " + num(scene.tip_radius_mm));
  const float flick = frame_flicker(cfg_, seed_, frame);
  if (flick != 1.0f) {
    background_.convertTo(work_, CV_32F, flick);
  } else {
    background_.copyTo(work_);
  }
  const cv::Mat* light = light_.empty() ? nullptr : &light_;
  Rasteriser raster(work_, acc_);
  const double z_bottom = project_footprint(model_, scene.object_bottom, poly_px_);
  const bool hiding = frame >= faults_.hide_led_from && frame < faults_.hide_led_from + faults_.hide_led_frames;
  ScenePainter painter(raster, model_, cfg_, scene, light, flick, poly_px_, z_bottom, disc_px_);
  painter.paint(hiding ? faults_.hide_led_finger : -1);
  add_led_bloom(work_, cfg_, painter.led_px, painter.led_r);
  return finish_frame(frame);
}

// The optics and the sensor: blur, then noise, then 8 bits.
cv::Mat SimCamera::finish_frame(int frame) {
  if (cfg_.blur_sigma_px > 0)
    cv::GaussianBlur(work_, work_, cv::Size(0, 0), cfg_.blur_sigma_px, cfg_.blur_sigma_px, cv::BORDER_REPLICATE);
  // Sensor noise: the extra noise of the fault is independent of the usual, so the
  // standard deviations add in quadrature.
  const double extra = frame >= faults_.extra_noise_from ? faults_.extra_noise_sigma : 0.0;
  const double sigma = std::hypot(cfg_.noise_sigma, extra);
  if (sigma > 0) {
    noise_.create(work_.size(), CV_32F);
    cv::RNG rng(mix(seed_, static_cast<std::uint64_t>(frame)));
    rng.fill(noise_, cv::RNG::NORMAL, 0.0, sigma);
    work_ += noise_;
  }
  cv::Mat out;
  work_.convertTo(out, CV_8U);  // rounds and clips to 0..255
  return out;
}

}  // namespace vgrasp
