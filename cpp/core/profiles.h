// Realism profiles of the simulated world: named sets of configuration values that are
// applied before a configuration file's keys, so that keys written in the file override
// the profile ("ideal": the exact world of the regression tests; "realistic"; "harsh").
// Each value's per-profile setting and its source are listed in docs/configuration.md.
// The values drawn per trial from these bounds are never told to the controller.
#pragma once

#include <array>
#include <string>

namespace vgrasp {

struct Config;
struct CameraConfig;
struct RealismConfig;

inline constexpr std::array<const char*, 3> kRealismProfiles = {"ideal", "realistic", "harsh"};

/// Sets every profile-controlled value of `c` to the named profile's.
/// Throws ConfigError for an unknown name.
void apply_profile(Config& c, const std::string& profile);

/// The [realism] section of a profile (`profile` one of kRealismProfiles; anything else
/// gives "realistic"'s values under that name: apply_profile checks the name).
RealismConfig realism_profile(const std::string& profile);

/// The camera's share of a profile (cpp/core/camera_profile.cpp). `profile` is one of
/// kRealismProfiles (checked by apply_profile).
void apply_camera_profile(CameraConfig& c, const std::string& profile);

}  // namespace vgrasp
