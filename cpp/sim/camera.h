// The camera under the transparent table: a pinhole camera at a pose and with intrinsics
// drawn at random per trial within CameraConfig's bounds (never told to the controller),
// and a renderer of the scene as it sees it, drawn with OpenCV: the object's footprint
// (dark on the lit table), the fingertips and their LEDs (bright spots), with lens blur
// and sensor noise. Faults can be injected: an LED hidden for some frames, a dropped
// frame, extra noise from some frame on. docs/camera.md describes the model and the frames.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "core/config.h"
#include "core/geometry.h"

namespace vgrasp {

struct CameraModel {
  int width = 640, height = 480;
  double fx = 2000, fy = 2000, cx = 319.5, cy = 239.5;
  /// world -> camera rotation; with a mirror in the optical path (CameraConfig::mirror)
  /// it is a reflection (camera x negated, det R = -1).
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();  ///< world -> camera translation, mm
  /// Radial lens distortion: the normalised image point (x, y) = (Xc.x, Xc.y) / Xc.z is
  /// scaled by 1 + k1 (x^2 + y^2) before the intrinsics (k1 < 0 barrel, > 0 pincushion).
  double k1 = 0.0;
  /// How a random camera was mounted (for tests and reports; the controller never sees it).
  struct Mount {
    double tilt_rad = 0.0;       ///< optical axis off vertical
    double toward_rad = 0.0;     ///< direction (in the table's x, y) the axis leans to
    double yaw_rad = 0.0;        ///< rotation about the optical axis
    double distance_mm = 0.0;    ///< optical centre to the aim point, along the axis
    Vec2 aim_mm = Vec2::Zero();  ///< the table point the axis passes through
    bool mirrored = false;
    double distortion = 0.0;  ///< radial distortion at the image corner, fraction of its radius
  } mount;
  /// Pixel of a world point (mm); nullopt when behind the camera, or (barrel distortion)
  /// so far off the axis that the lens model folds back.
  std::optional<Vec2> project(const Eigen::Vector3d& world_mm) const noexcept;
  /// d(u, v) / d(x, y) at a world point moved in its horizontal plane (px per mm); nullopt
  /// when behind the camera. Its determinant is negative for a mirrored camera.
  std::optional<Eigen::Matrix2d> plane_jacobian(const Eigen::Vector3d& world_mm) const noexcept;
  /// The optical centre in world mm (-R^T t).
  Eigen::Vector3d centre_world() const noexcept { return -R.transpose() * t; }
  /// The nominal camera of a config: on the axis, no tilt or yaw, focal_px, distance_mm
  /// (optical centre at (0, 0, -distance_mm), R = identity; cfg.mirror and the lens
  /// distortion are not applied).
  /// Throws InputError for impossible camera settings.
  static CameraModel nominal(const CameraConfig& cfg);
  /// A camera drawn within the config's bounds (uniform), reproducible from the seed:
  /// distance, focal length and principal point jittered, the optical axis tilted off
  /// vertical (uniform over the cone of tilt_max_deg) and yawed about itself, aimed at a
  /// point of the table shifted up to shift_max_mm from the origin in x and y, mirrored
  /// when cfg.mirror (or with probability cfg.mirror_probability), with a radial distortion
  /// within +-cfg.distortion_max at the image corner. Throws InputError for impossible
  /// camera settings.
  static CameraModel random(const CameraConfig& cfg, std::uint64_t seed);
};

/// Where a fingertip's LED sits: the tip sphere's lowest point (facing the camera below).
inline Eigen::Vector3d led_point(const Eigen::Vector3d& tip_centre_mm, double tip_radius_mm) {
  return tip_centre_mm - Eigen::Vector3d(0.0, 0.0, tip_radius_mm);
}

/// Faults injected into the camera's frames. Frame numbers count render() calls from 0.
struct CameraFaults {
  int hide_led_finger = -1;      ///< this finger's LED is not seen ...
  int hide_led_from = 0;         ///< ... from this frame ...
  int hide_led_frames = 0;       ///< ... for this many frames
  std::vector<int> drop_frames;  ///< these frames are not delivered
  double extra_noise_sigma = 0;  ///< added to the noise ...
  int extra_noise_from = 0;      ///< ... from this frame on
};

/// What the camera sees: positions in world mm.
struct CameraScene {
  std::vector<Eigen::Vector3d> object_bottom;   ///< the footprint polygon (object on or above the table)
  std::array<Eigen::Vector3d, 4> fingertips{};  ///< tip sphere centres
  double tip_radius_mm = 6.0;
  /// Each finger's links as a chain of capsules: chain[f][k] to chain[f][k + 1] is link
  /// k + 1 (proximal, middle, distal), drawn when CameraConfig::hand_silhouette and
  /// link_radius_mm > 0.
  std::array<std::array<Eigen::Vector3d, 4>, 4> finger_chains{};
  double link_radius_mm = 0.0;  ///< 0: the links are not drawn
};

/// Renders what a CameraModel sees. Drawing order follows depth: a fingertip whose lowest
/// point is above the object's bottom face is hidden behind the footprint, otherwise it is
/// drawn over it. Noise is deterministic from (noise_seed, frame number).
class SimCamera {
 public:
  /// Frames have the model's size (cfg.width and cfg.height are the model's business).
  /// Throws InputError for impossible settings (a model image outside 8..16384 px a side,
  /// negative blur or noise, levels outside 0..255, a fault on a finger other than 0..3).
  SimCamera(const CameraModel& model, const CameraConfig& cfg, std::uint64_t noise_seed = 1, CameraFaults faults = {});
  /// The next frame, CV_8UC1 (grey), or nullopt for a dropped frame. Advances the frame count.
  /// The returned image is a new Mat each call (not shared with the camera).
  std::optional<cv::Mat> render(const CameraScene& scene);
  int frames() const { return frame_; }
  const CameraModel& model() const { return model_; }

 private:
  /// Blurs, adds the sensor noise to and quantises the frame drawn in work_.
  cv::Mat finish_frame(int frame);

  CameraModel model_;
  CameraConfig cfg_;
  CameraFaults faults_;
  std::uint64_t seed_;
  int frame_ = 0;
  cv::Mat work_;                           // CV_32F luminance of the frame being drawn
  cv::Mat background_;                     // CV_32F lit table with its vignette and light gradient (fixed per camera)
  cv::Mat light_;                          // CV_32F light gradient (1 + g) on the shapes; empty when uniform
  cv::Mat noise_;                          // CV_32F noise field of the current frame
  std::vector<float> acc_;                 // coverage accumulation rows of the polygon rasteriser
  std::vector<Vec2> poly_px_;              // projected footprint
  std::vector<Vec2> disc_px_;              // disc (fingertip or LED) being drawn
  std::vector<Eigen::Vector3d> edge_pts_;  // footprint outline subdivided for the lens's curvature
};

}  // namespace vgrasp
