// The command-line conventions of vgrasp's executables, on CLI11 (Debian's libcli11-dev,
// header-only): "--name VALUE" and "--name=VALUE" are the same, a repeated option takes its
// last value, a flag takes no value, and any argument CLI11 does not know is an unknown
// argument. Values arrive as text, in command-line order, and each executable converts
// them itself so that its messages name the flag. Bad flags become vgrasp::InputError
// (exit code 2 in both executables).
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/errors.h"

namespace vgrasp::cli {

/// Help in the executables' layout: their own usage lines and paragraph, then the flags
/// by group, then the footer.
class Formatter : public CLI::Formatter {
 public:
  explicit Formatter(std::string usage) : usage_(std::move(usage)) {}
  std::string make_usage(const CLI::App*, std::string) const override { return usage_; }

 private:
  std::string usage_;
};

/// Applies the conventions above to a fresh app (before its options are added); `usage`
/// opens the help (the usage lines and what the executable does, ending in a newline).
inline void apply_conventions(CLI::App& app, const std::string& usage) {
  app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast)->disable_flag_override();
  app.allow_extras();  // reported by parse() in the executables' own words
  app.set_help_flag("-h,--help", "this text");
  auto formatter = std::make_shared<Formatter>(usage);
  formatter->column_width(32);
  app.formatter(formatter);
}

/// An option taking one value, handed as text to `take` when it is parsed (so that two
/// options writing the same setting keep the command line's order).
inline CLI::Option* value_option(CLI::App& app, const std::string& name, const std::string& type_name,
                                 const std::string& help, std::function<void(const std::string&)> take) {
  return app.add_option_function<std::string>(name, std::move(take), help)->type_name(type_name)->trigger_on_parse();
}

/// A flag (no value), `take` called when it is parsed.
inline CLI::Option* flag(CLI::App& app, const std::string& name, const std::string& help, std::function<void()> take) {
  return app.add_flag_callback(name, std::move(take), help)->trigger_on_parse();
}

enum class Parsed { Run, Help };

/// Parses the command line into the app's options. Help when -h/--help was given (the
/// caller prints app.help() and exits 0); InputError for an unknown argument, a missing
/// value or a value given to a flag, and whatever the options' own conversions throw.
inline Parsed parse(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    return Parsed::Help;
  } catch (const CLI::ParseError& e) {
    throw InputError(e.what());
  }
  const std::vector<std::string> rest = app.remaining();
  if (!rest.empty()) throw InputError("unknown argument \"" + rest.front() + "\"");
  return Parsed::Run;
}

}  // namespace vgrasp::cli
