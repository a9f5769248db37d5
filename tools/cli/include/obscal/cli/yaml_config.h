// CLI11 configuration files in YAML: `--config FILE` takes a YAML map whose keys are the long option
// names without the leading dashes (`local-topic: /odom`, `time-offset-search: [-5, 5]`). Command-line
// values override the file. A key that is not among setValidKeys' (when set) is refused with
// CLI::ConversionError naming the key, its line and the nearest valid key; so are keys and list
// elements that are not scalars.
#pragma once

#include <istream>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

namespace obscal::cli {

// Registers --config FILE with a YamlConfig whose valid keys are the long names of the options
// registered so far, deprecated spellings excepted (deprecated_option.h): call it last.
void addConfigFileOption(CLI::App& app);

class YamlConfig : public CLI::Config {
 public:
  std::string to_config(const CLI::App* app, bool default_also, bool write_description, std::string prefix) const override;
  std::vector<CLI::ConfigItem> from_config(std::istream& input) const override;
  void setValidKeys(std::vector<std::string> keys) { valid_keys_ = std::move(keys); }

 private:
  std::vector<std::string> valid_keys_;
};

}  // namespace obscal::cli
