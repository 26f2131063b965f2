// The camera's share of the realism profiles (profiles.h). Until the camera model grows
// its realistic mount, every profile keeps CameraConfig's defaults.
#include "core/config.h"
#include "core/profiles.h"

namespace vgrasp {

void apply_camera_profile(CameraConfig& c, const std::string& profile) {
  (void)profile;
  c = CameraConfig{};
}

}  // namespace vgrasp
