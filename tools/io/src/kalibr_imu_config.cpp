#include "obscal/io/kalibr_imu_config.h"

#include <vector>

#include <yaml-cpp/yaml.h>

#include "obscal/io/decimal.h"
#include "obscal/io/input_error.h"
#include "obscal/io/printable_text.h"
#include "yaml_input.h"

namespace obscal::io {
namespace {

constexpr const char* kDensityKeys[] = {"gyroscope_noise_density", "gyroscope_random_walk",
                                        "accelerometer_noise_density", "accelerometer_random_walk"};

using detail::lineOf;

// The map node holding the noise keys, and the source name for errors.
struct NoiseMap {
  YAML::Node node;
  std::string source;
};

// Kalibr names the IMUs of a chain imu0, imu1, ...
bool isChainKey(const std::string& key) {
  return key.size() > 3 && key.compare(0, 3, "imu") == 0 &&
         key.find_first_not_of("0123456789", 3) == std::string::npos;
}

bool holdsNoiseKeys(const YAML::Node& map) {
  for (const char* key : kDensityKeys) {
    if (map[key]) return true;
  }
  return false;
}

NoiseMap findNoiseMap(const YAML::Node& root, const std::string& source, const std::string& chain_entry) {
  if (!chain_entry.empty()) {
    const YAML::Node entry = root[chain_entry];
    if (!entry) throw InputError(source, 0, "no entry '" + printableText(chain_entry) + "'");
    if (!entry.IsMap()) throw InputError(source, lineOf(entry), "'" + printableText(chain_entry) + "' is not a map");
    return {entry, source + ":" + chain_entry};
  }
  if (holdsNoiseKeys(root)) return {root, source};
  std::vector<std::string> entries;
  for (const auto& item : root) {
    if (item.first.IsScalar() && item.second.IsMap() && isChainKey(item.first.Scalar())) {
      entries.push_back(item.first.Scalar());
    }
  }
  if (entries.empty()) {
    throw InputError(source, 0,
                     "no IMU noise: expected gyroscope_noise_density, gyroscope_random_walk, "
                     "accelerometer_noise_density, accelerometer_random_walk at the top level (Kalibr imu.yaml, "
                     "EuRoC sensor.yaml) or under an imuN entry (Kalibr imu chain)");
  }
  if (entries.size() > 1) {
    std::string names;
    for (const std::string& e : entries) names += (names.empty() ? "" : ", ") + e;
    throw InputError(source, 0, "holds several IMUs (" + names + "): name the one to read");
  }
  return {root[entries.front()], source + ":" + entries.front()};
}

double positiveNumber(const NoiseMap& map, const char* key) {
  const YAML::Node value = map.node[key];
  if (!value) throw InputError(map.source, 0, std::string("missing key '") + key + "'");
  if (!value.IsScalar()) throw InputError(map.source, lineOf(value), std::string("'") + key + "' must be a number");
  const std::optional<double> number = parseFiniteDouble(value.Scalar());
  if (!number) {
    throw InputError(map.source, lineOf(value),
                     std::string("'") + key + "' is " + quotedField(value.Scalar()) + ", not a finite number");
  }
  if (*number <= 0.0) {
    throw InputError(map.source, lineOf(value), std::string("'") + key + "' must be > 0, is " + value.Scalar());
  }
  return *number;
}

double rateOf(const NoiseMap& map) {
  const bool kalibr = static_cast<bool>(map.node["update_rate"]);
  const bool euroc = static_cast<bool>(map.node["rate_hz"]);
  if (!kalibr && !euroc) throw InputError(map.source, 0, "missing key 'update_rate' (Kalibr) or 'rate_hz' (EuRoC)");
  if (kalibr && euroc) {
    const double update_rate = positiveNumber(map, "update_rate");
    if (update_rate != positiveNumber(map, "rate_hz")) {
      throw InputError(map.source, lineOf(map.node["rate_hz"]), "'update_rate' and 'rate_hz' disagree");
    }
    return update_rate;
  }
  return positiveNumber(map, kalibr ? "update_rate" : "rate_hz");
}

void checkSensorType(const NoiseMap& map) {
  const YAML::Node type = map.node["sensor_type"];
  if (type && (!type.IsScalar() || type.Scalar() != "imu")) {
    throw InputError(map.source, lineOf(type),
                     "'sensor_type' is " + (type.IsScalar() ? quotedField(type.Scalar()) : std::string("not a scalar")) +
                         ", not 'imu'");
  }
}

KalibrImuConfig configOf(const NoiseMap& map) {
  checkSensorType(map);
  KalibrImuConfig config;
  config.source = map.source;
  config.gyroscope_noise_density = positiveNumber(map, "gyroscope_noise_density");
  config.gyroscope_random_walk = positiveNumber(map, "gyroscope_random_walk");
  config.accelerometer_noise_density = positiveNumber(map, "accelerometer_noise_density");
  config.accelerometer_random_walk = positiveNumber(map, "accelerometer_random_walk");
  config.rate_hz = rateOf(map);
  if (const YAML::Node topic = map.node["rostopic"]) {
    if (!topic.IsScalar() || topic.Scalar().empty()) {
      throw InputError(map.source, lineOf(topic), "'rostopic' must be a topic name");
    }
    config.rostopic = topic.Scalar();
  }
  return config;
}

}  // namespace

KalibrImuConfig parseKalibrImuConfig(const std::string& text, const std::string& source,
                                     const std::string& chain_entry) {
  const YAML::Node root = detail::parseYamlText(text, source);
  if (!root.IsMap()) throw InputError(source, 0, "expected a YAML map of IMU parameters");
  // Every node is tested (defined, scalar, map) before it is read; the catch is a safety net that
  // keeps the contract (InputError only) should yaml-cpp throw where that is not expected.
  try {
    return configOf(findNoiseMap(root, source, chain_entry));
  } catch (const YAML::Exception& e) {
    throw InputError(source, 0, "unexpected YAML structure: " + printableText(e.msg));
  }
}

KalibrImuConfig readKalibrImuConfig(const std::string& path, const std::string& chain_entry) {
  return parseKalibrImuConfig(detail::readWholeFile(path), path, chain_entry);
}

}  // namespace obscal::io
