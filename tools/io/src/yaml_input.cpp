#include "yaml_input.h"

#include <filesystem>
#include <fstream>
#include <iterator>

#include "obscal/io/decimal.h"
#include "obscal/io/input_error.h"
#include "obscal/io/printable_text.h"

namespace obscal::io::detail {

std::size_t lineOf(const YAML::Node& node) {
  const int line = node.Mark().line;
  return line >= 0 ? static_cast<std::size_t>(line) + 1 : 0;
}

std::string readWholeFile(const std::string& path) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) throw InputError(path, 0, "is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot open file (missing or unreadable)");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(path, 0, "read error");
  return text;
}

YAML::Node parseYamlText(const std::string& text, const std::string& source) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(source, e.mark.line >= 0 ? static_cast<std::size_t>(e.mark.line) + 1 : 0,
                     "not valid YAML: " + printableText(e.msg));
  }
}

namespace {

std::string foundText(const YAML::Node& value) {
  return value.IsScalar() ? quotedField(value.Scalar()) : std::string("not a scalar");
}

// The sequence at `key`, checked for its length.
YAML::Node sequenceAt(const YamlMap& map, const std::string& key, std::optional<std::size_t> count, const char* what) {
  const YAML::Node value = map.required(key);
  if (!value.IsSequence()) throw InputError(map.source, lineOf(value), map.label(key) + " must be a list of " + what);
  if (count && value.size() != *count) {
    throw InputError(map.source, lineOf(value),
                     map.label(key) + " must hold " + std::to_string(*count) + " " + what + ", holds " +
                         std::to_string(value.size()));
  }
  return value;
}

}  // namespace

YAML::Node YamlMap::required(const std::string& key) const {
  const YAML::Node value = node[key];
  if (!value) throw InputError(source, entry.empty() ? 0 : lineOf(node), "missing key " + label(key));
  return value;
}

YAML::Node requiredScalar(const YamlMap& map, const std::string& key, const char* what) {
  const YAML::Node value = map.required(key);
  if (!value.IsScalar()) throw InputError(map.source, lineOf(value), map.label(key) + " must be a " + what);
  return value;
}

double finiteNumber(const YamlMap& map, const YAML::Node& value, const std::string& key) {
  const std::optional<double> number = value.IsScalar() ? parseFiniteDouble(value.Scalar()) : std::nullopt;
  if (!number) throw InputError(map.source, lineOf(value), map.label(key) + " is " + foundText(value) + ", not a finite number");
  return *number;
}

int integerNumber(const YamlMap& map, const YAML::Node& value, const std::string& key) {
  const std::optional<int> number = value.IsScalar() ? parseInteger(value.Scalar()) : std::nullopt;
  if (!number) throw InputError(map.source, lineOf(value), map.label(key) + " is " + foundText(value) + ", not an integer");
  return *number;
}

std::vector<double> numberSequence(const YamlMap& map, const std::string& key, std::optional<std::size_t> count) {
  std::vector<double> numbers;
  for (const YAML::Node& item : sequenceAt(map, key, count, "numbers")) numbers.push_back(finiteNumber(map, item, key));
  return numbers;
}

std::vector<int> integerSequence(const YamlMap& map, const std::string& key, std::optional<std::size_t> count) {
  std::vector<int> numbers;
  for (const YAML::Node& item : sequenceAt(map, key, count, "integers")) numbers.push_back(integerNumber(map, item, key));
  return numbers;
}

}  // namespace obscal::io::detail
