// Realism profiles: see profiles.h.
#include "core/profiles.h"

#include "core/config.h"
#include "core/errors.h"

namespace vgrasp {

void apply_profile(Config& c, const std::string& profile) {
  bool known = false;
  for (const char* p : kRealismProfiles) known = known || profile == p;
  if (!known) throw ConfigError("realism.profile: expected \"ideal\", \"realistic\" or \"harsh\", got \"" + profile + "\"");
  apply_camera_profile(c.camera, profile);
}

}  // namespace vgrasp
