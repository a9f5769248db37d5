// Shared by the readers of YAML files (Kalibr's imu, target and camchain files): reading the file,
// parsing it and checking scalar fields, every failure an InputError naming the file, the line
// (from 1, where YAML gives one) and the key.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace obscal::io::detail {

// A node's line, counted from 1 (0: YAML gives none).
std::size_t lineOf(const YAML::Node& node);

// The whole file. InputError: a directory, missing or unreadable.
std::string readWholeFile(const std::string& path);

// The YAML document of `text`. InputError naming `source` and the line: not valid YAML.
YAML::Node parseYamlText(const std::string& text, const std::string& source);

// A map of the document, with what names it in errors: the file, and `entry` for a map nested
// under a key ("cam1": its keys are named "cam1.intrinsics"; a missing key is reported at the
// entry's line). The top-level map has no entry.
struct YamlMap {
  YAML::Node node;
  std::string source;
  std::string entry;

  // The key as errors name it.
  std::string label(const std::string& key) const { return "'" + (entry.empty() ? key : entry + "." + key) + "'"; }
  // The key's node, which must exist: InputError "missing key" otherwise.
  YAML::Node required(const std::string& key) const;
};

// The key, checked to be a scalar ("must be a <what>": "number", "topic name").
YAML::Node requiredScalar(const YamlMap& map, const std::string& key, const char* what);

// The value of a scalar as a finite double / an int (parseFiniteDouble, parseInteger), else
// InputError naming the key, its line and the text found.
double finiteNumber(const YamlMap& map, const YAML::Node& value, const std::string& key);
int integerNumber(const YamlMap& map, const YAML::Node& value, const std::string& key);

// A sequence of finite numbers / of ints; with `count`, of exactly that many. InputError otherwise.
std::vector<double> numberSequence(const YamlMap& map, const std::string& key,
                                   std::optional<std::size_t> count = std::nullopt);
std::vector<int> integerSequence(const YamlMap& map, const std::string& key,
                                 std::optional<std::size_t> count = std::nullopt);

}  // namespace obscal::io::detail
