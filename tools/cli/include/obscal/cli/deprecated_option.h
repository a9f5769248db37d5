// Old spellings of an option that users have in scripts (README, docs, launch files), kept for a
// while so that those keep working.
//
// Contract
//   addDeprecatedOption registers `old_name` (taking one value) hidden from --help (group "") and
//   from the --config keys. When it is given, `tool: note: OLD is deprecated; use NEW` (plus `hint`)
//   goes to `note`, and the value, passed through `convert` (e.g. ms -> s; identity when empty),
//   is added to the option `new_name` as if that had been given, so the new option's checks and
//   conversion apply. `new_name` must already be registered on `app` (CLI::OptionNotFound).
#pragma once

#include <functional>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

namespace obscal::cli {

using ValueConversion = std::function<std::string(const std::string&)>;

void addDeprecatedOption(CLI::App& app, const std::string& tool, const std::string& old_name,
                         const std::string& new_name, const std::string& hint = "", ValueConversion convert = {},
                         std::ostream& note = std::cerr);

// "2.5" -> 2.5 * factor, with 17 significant digits; an unparsable value passes unchanged (the new
// option's check then names it).
ValueConversion scaleBy(double factor);

// True for options registered by addDeprecatedOption.
bool isDeprecated(const CLI::Option& option);

}  // namespace obscal::cli
