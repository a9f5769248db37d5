#include "obscal/cli/yaml_config.h"

#include <algorithm>
#include <memory>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "obscal/cli/deprecated_option.h"
#include "obscal/io/printable_text.h"

namespace obscal::cli {
namespace {

std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

}  // namespace

std::vector<CLI::ConfigItem> YamlConfig::from_config(std::istream& input) const {
  YAML::Node root;
  try {
    root = YAML::Load(input);
  } catch (const YAML::Exception& e) {
    throw CLI::ConversionError("config file is not valid YAML: " + std::string(e.what()));
  }
  std::vector<CLI::ConfigItem> parsed;
  if (root.IsNull()) return parsed;
  if (!root.IsMap()) throw CLI::ConversionError("config file must be a YAML map of option names to values");
  for (const auto& entry : root) {
    CLI::ConfigItem item;
    if (!entry.first.IsScalar()) {
      throw CLI::ConversionError("config file: line " + std::to_string(entry.first.Mark().line + 1) +
                                 ": a key must be an option name, not a list or a map");
    }
    item.name = entry.first.Scalar();
    if (!valid_keys_.empty() && std::find(valid_keys_.begin(), valid_keys_.end(), item.name) == valid_keys_.end()) {
      std::string nearest;
      std::size_t best = std::string::npos;
      for (const std::string& key : valid_keys_) {
        const std::size_t d = editDistance(item.name.substr(0, 200), key);
        if (d < best) best = d, nearest = key;
      }
      throw CLI::ConversionError("config file: line " + std::to_string(entry.first.Mark().line + 1) + ": '" +
                                 io::printableText(item.name.substr(0, 64)) + "' is not an option; did you mean '" +
                                 nearest + "'?");
    }
    const YAML::Node& value = entry.second;
    if (value.IsSequence()) {
      for (const auto& element : value) {
        if (!element.IsScalar()) {
          throw CLI::ConversionError("config key '" + io::printableText(item.name) + "' (line " +
                                     std::to_string(element.Mark().line + 1) +
                                     "): list elements must be scalars, not lists or maps");
        }
        item.inputs.push_back(element.Scalar());
      }
    } else if (value.IsScalar()) {
      item.inputs.push_back(value.Scalar());
    } else {
      throw CLI::ConversionError("config key '" + io::printableText(item.name) + "' must be a scalar or a list");
    }
    parsed.push_back(item);
  }
  return parsed;
}

std::string YamlConfig::to_config(const CLI::App* app, bool default_also, bool, std::string) const {
  // The effective configuration, as a YAML file that --config reads back.
  YAML::Emitter out;
  out << YAML::BeginMap;
  for (const CLI::Option* option : app->get_options()) {
    if (option->get_lnames().empty() || option->get_lnames().front() == "help" ||
        option->get_lnames().front() == "config" || isDeprecated(*option)) {
      continue;
    }
    std::vector<std::string> values = option->results();
    if (values.empty() && default_also && !option->get_default_str().empty()) {
      // CLI11 prints a vector default as "[a,b]": split it back into its elements.
      std::string text = option->get_default_str();
      if (text.size() > 1 && text.front() == '[' && text.back() == ']') {
        std::stringstream elements(text.substr(1, text.size() - 2));
        for (std::string element; std::getline(elements, element, ',');) values.push_back(element);
      } else {
        values = {text};
      }
    }
    if (values.empty()) continue;
    out << YAML::Key << option->get_lnames().front();
    if (values.size() == 1) {
      out << YAML::Value << values.front();
    } else {
      out << YAML::Value << YAML::Flow << values;
    }
  }
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

void addConfigFileOption(CLI::App& app) {
  auto formatter = std::make_shared<YamlConfig>();
  // A key of the config file that is no option is refused, naming the nearest option.
  std::vector<std::string> keys;
  for (const CLI::Option* option : app.get_options()) {
    if (!option->get_lnames().empty() && !isDeprecated(*option)) keys.push_back(option->get_lnames().front());
  }
  formatter->setValidKeys(keys);
  app.config_formatter(formatter);
  app.set_config("--config", "", "YAML file of options (keys: the long option names)");
}

}  // namespace obscal::cli
