// The effective configuration as a toml++ table, for the TOML text (Config::to_toml) and
// for bindings that hand it on without printing and re-parsing it. Kept out of config.h
// so that only the files that need toml++ include it.
#pragma once

#include <toml++/toml.h>

#include "core/config.h"

namespace vgrasp {

/// Every section and key of the configuration, as Config::to_toml prints them.
toml::table config_table(const Config& config);

}  // namespace vgrasp
