// CLI11 configuration files in YAML: `--config FILE` takes a YAML map whose keys are the long option
// names without the leading dashes (`local-topic: /odom`, `time-offset-search: [-5, 5]`). Command-line
// values override the file. Unknown keys are reported by CLI11 as errors naming the key.
#pragma once

#include <istream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace obscal::tools {

class YamlConfig : public CLI::Config {
 public:
  std::string to_config(const CLI::App* app, bool default_also, bool write_description, std::string prefix) const override;
  std::vector<CLI::ConfigItem> from_config(std::istream& input) const override;
};

}  // namespace obscal::tools
