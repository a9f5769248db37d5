#include "obscal/io/kalibr_target_config.h"

#include <sstream>

#include <yaml-cpp/yaml.h>

#include "obscal/core/errors.h"
#include "obscal/io/atomic_file.h"
#include "obscal/io/decimal.h"
#include "obscal/io/input_error.h"
#include "obscal/io/printable_text.h"
#include "yaml_input.h"

namespace obscal::io {
namespace {

using detail::lineOf;
using detail::YamlMap;

int countAt(const YamlMap& map, const char* key, int minimum, int maximum) {
  const YAML::Node value = detail::requiredScalar(map, key, "integer");
  const int count = detail::integerNumber(map, value, key);
  if (count < minimum || count > maximum) {
    throw InputError(map.source, lineOf(value),
                     map.label(key) + " is " + std::to_string(count) + ", must be in [" + std::to_string(minimum) + ", " +
                         std::to_string(maximum) + "]");
  }
  return count;
}

double lengthAt(const YamlMap& map, const char* key, bool may_be_zero) {
  const YAML::Node value = detail::requiredScalar(map, key, "number");
  const double length = detail::finiteNumber(map, value, key);
  if (length < 0.0 || (!may_be_zero && length == 0.0)) {
    throw InputError(map.source, lineOf(value), map.label(key) + " must be " + (may_be_zero ? ">= 0" : "> 0") + ", is " +
                                                    quotedField(value.Scalar()));
  }
  return length;
}

CalibrationTarget aprilGridOf(const YamlMap& map) {
  AprilGridParameters p;
  p.tag_cols = countAt(map, "tagCols", 1, kMaxAprilGridTags);
  p.tag_rows = countAt(map, "tagRows", 1, kMaxAprilGridTags);
  if (p.tag_cols * p.tag_rows > kMaxAprilGridTags) {
    throw InputError(map.source, lineOf(map.node["tagRows"]),
                     "'tagCols' x 'tagRows' = " + std::to_string(p.tag_cols * p.tag_rows) + " tags, more than the " +
                         std::to_string(kMaxAprilGridTags) + " distinct codes of tag36h11");
  }
  p.tag_size_m = lengthAt(map, "tagSize", false);
  p.tag_spacing = lengthAt(map, "tagSpacing", true);
  if (const YAML::Node offset = map.node["codeOffset"]) {
    if (detail::integerNumber(map, offset, "codeOffset") != 0) {
      throw InputError(map.source, lineOf(offset),
                       "'codeOffset' " + quotedField(offset.Scalar()) +
                           " is not supported: the grid's tags must carry the ids 0 .. tagCols tagRows - 1");
    }
  }
  return CalibrationTarget::aprilGrid(p);
}

CalibrationTarget checkerboardOf(const YamlMap& map) {
  CheckerboardParameters p;
  p.corner_cols = countAt(map, "targetCols", 2, kMaxCheckerboardCorners);
  p.corner_rows = countAt(map, "targetRows", 2, kMaxCheckerboardCorners);
  p.row_spacing_m = lengthAt(map, "rowSpacingMeters", false);
  p.col_spacing_m = lengthAt(map, "colSpacingMeters", false);
  return CalibrationTarget::checkerboard(p);
}

CalibrationTarget targetOf(const YamlMap& map) {
  const YAML::Node type = detail::requiredScalar(map, "target_type", "target type name");
  const std::string& name = type.Scalar();
  if (name == "aprilgrid") return aprilGridOf(map);
  if (name == "checkerboard") return checkerboardOf(map);
  if (name == "circlegrid") {
    throw InputError(map.source, lineOf(type), "'target_type' 'circlegrid' is not supported (supported: aprilgrid, checkerboard)");
  }
  throw InputError(map.source, lineOf(type),
                   "'target_type' is " + quotedField(name) + ", not one of the accepted 'aprilgrid', 'checkerboard'");
}

}  // namespace

CalibrationTarget parseKalibrTargetConfig(const std::string& text, const std::string& source) {
  const YAML::Node root = detail::parseYamlText(text, source);
  if (!root.IsMap()) throw InputError(source, 0, "expected a YAML map of target parameters (Kalibr target.yaml)");
  // Every node is tested (defined, scalar) before it is read, and the counts and lengths before the
  // target is built; the catches keep the contract (InputError only) should either throw anyway.
  try {
    return targetOf({root, source, ""});
  } catch (const YAML::Exception& e) {
    throw InputError(source, 0, "unexpected YAML structure: " + printableText(e.msg));
  } catch (const InputError&) {
    throw;
  } catch (const InvalidArgument& e) {
    throw InputError(source, 0, e.what());
  }
}

CalibrationTarget readKalibrTargetConfig(const std::string& path) {
  return parseKalibrTargetConfig(detail::readWholeFile(path), path);
}

std::string kalibrTargetConfigText(const CalibrationTarget& target) {
  std::ostringstream out;
  out << "target_type: '" << kalibrName(target.kind()) << "'\n";
  if (target.kind() == TargetKind::kAprilGrid) {
    const AprilGridParameters& p = target.aprilGridParameters();
    out << "tagCols: " << p.tag_cols << "\n"
        << "tagRows: " << p.tag_rows << "\n"
        << "tagSize: " << formatRoundTripDouble(p.tag_size_m) << "\n"
        << "tagSpacing: " << formatRoundTripDouble(p.tag_spacing) << "\n"
        << "codeOffset: 0\n";
  } else {
    const CheckerboardParameters& p = target.checkerboardParameters();
    out << "targetCols: " << p.corner_cols << "\n"
        << "targetRows: " << p.corner_rows << "\n"
        << "rowSpacingMeters: " << formatRoundTripDouble(p.row_spacing_m) << "\n"
        << "colSpacingMeters: " << formatRoundTripDouble(p.col_spacing_m) << "\n";
  }
  return out.str();
}

void writeKalibrTargetConfig(const std::string& path, const CalibrationTarget& target) {
  writeTextFileAtomically(path, kalibrTargetConfigText(target));
}

}  // namespace obscal::io
