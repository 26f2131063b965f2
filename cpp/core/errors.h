// Typed errors of vgrasp. Every error the library raises derives from vgrasp::Error;
// the Python module maps each class to an exception of the same name, and the command
// line maps each to an exit code (the README's table: 2 for InputError and ConfigError).
#pragma once

#include <stdexcept>
#include <string>

namespace vgrasp {

/// Root of every error vgrasp raises.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

/// Bad input data: an unreadable image, a seed outside the image or on the background,
/// a region too small, a malformed or degenerate contour. Exit code 2.
class InputError : public Error {
 public:
  explicit InputError(const std::string& what) : Error(what) {}
};

/// A configuration that cannot be used: unknown key, wrong type, impossible value.
/// The message always names the key ("ga.population: ..."). Exit code 2.
class ConfigError : public Error {
 public:
  explicit ConfigError(const std::string& what) : Error(what) {}
};

}  // namespace vgrasp
