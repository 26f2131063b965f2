// The camera's share of the realism profiles (profiles.h): the bounds within which each
// trial's camera, lens and light are drawn. docs/configuration.md ([camera]) lists every
// value with its source (the sources live in cpp/core/config_fields.cpp); they are noted here too. "ideal" is today's
// world: the defaults of CameraConfig, a nearly exact camera, uniform light, no hand but the fingertips.
#include "core/config.h"
#include "core/profiles.h"

namespace vgrasp {

namespace {

/// Settings shared by "realistic" and "harsh".
void mounted_by_a_person(CameraConfig& c) {
  c = CameraConfig{};
  c.width = 640, c.height = 480;  // a VGA machine-vision camera (data-sheet class), as today
  c.distance_mm = 500.0;          // vgrasp's assumption (the rig's table height), as today
  // 1.8 px/mm on the table: the widest-spread start LED (index/ring, 86 mm from the hand's
  // centre, plus the 4 mm calibration moves) stays inside the image's inscribed circle at
  // any rotation about the axis under the realistic bounds (docs/camera.md, "Field of view").
  c.focal_px = 900.0;
  c.yaw_max_deg = 180.0;       // the issue: any rotation about the optical axis
  c.mirror_probability = 0.5;  // the issue: mirrored or not
  c.object_level = 55.0;       // as today
  c.led_level = 255.0;         // the LEDs saturate the sensor (exposure set for the table)
  c.hand_silhouette = true;    // the issue: the whole hand as the camera sees it
  // The fingers are silhouettes too, as dark as the object can be (a flood fill from the
  // object would run into them): vgrasp's assumption, the hard case.
  c.fingertip_level = 80.0;
  c.link_level = 80.0;
  // Exposure leaves headroom below the LED threshold (235) for the brightest lit table:
  // vgrasp's assumption (how a person sets a camera up for LED tracking).
  c.background_level = 180.0;
}

}  // namespace

void apply_camera_profile(CameraConfig& c, const std::string& profile) {
  if (profile == "realistic") {
    mounted_by_a_person(c);
    c.distance_jitter_mm = 25.0;   // vgrasp's assumption: a tape-measured mount, +-5 %
    c.shift_max_mm = 10.0;         // vgrasp's assumption: aimed at the hand's centre by eye
    c.tilt_max_deg = 10.0;         // the issue: up to 10 deg off vertical
    c.focal_jitter = 0.10;         // the issue: focal length +-10 %
    c.principal_jitter_px = 20.0;  // the issue: principal point +-20 px
    c.distortion_max = 0.02;       // data-sheet class: C-mount machine-vision lenses, 0.1-2 % optical distortion
    c.vignette = 0.20;             // data-sheet class: relative illumination about 80 % at the corner
    c.light_gradient_max = 0.10;   // vgrasp's assumption: a room lamp to one side, +-10 % across the view
    c.flicker = 0.03;              // data-sheet class: mains-driven LED/fluorescent light, a few % ripple
    c.blur_sigma_px = 1.0;         // vgrasp's assumption: focused by hand
    c.noise_sigma = 3.0;           // data-sheet class: 8-bit CMOS at low gain, about 1 % of full scale
    c.led_bloom_px = 1.5;          // vgrasp's assumption: a saturated LED's halo
    c.led_bloom_gain = 0.5;
  } else if (profile == "harsh") {
    mounted_by_a_person(c);
    c.distance_jitter_mm = 50.0;   // vgrasp's assumption: twice realistic
    c.shift_max_mm = 20.0;         // vgrasp's assumption: twice realistic
    c.tilt_max_deg = 20.0;         // the issue: harsh, 20 deg
    c.focal_jitter = 0.15;         // the issue: harsh, +-15 %
    c.principal_jitter_px = 30.0;  // the issue: harsh, +-30 px
    c.distortion_max = 0.04;       // vgrasp's assumption: a cheap wide lens, twice realistic
    c.vignette = 0.30;             // data-sheet class: relative illumination about 70 %
    c.light_gradient_max = 0.20;   // vgrasp's assumption: twice realistic
    c.flicker = 0.06;              // vgrasp's assumption: twice realistic
    c.blur_sigma_px = 1.3;         // vgrasp's assumption: slightly out of focus
    c.noise_sigma = 5.0;           // data-sheet class: 8-bit CMOS at high gain, about 2 % of full scale
    c.led_bloom_px = 3.0;          // vgrasp's assumption: twice realistic, twice as bright
    c.led_bloom_gain = 1.0;
    // Exposure with more headroom for the brighter light and halo: vgrasp's assumption.
    c.background_level = 160.0;
  } else {
    c = CameraConfig{};  // "ideal": today's camera
  }
}

}  // namespace vgrasp
