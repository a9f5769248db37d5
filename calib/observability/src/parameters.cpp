#include "obscal/observability/parameters.h"

#include <cmath>

#include "obscal/core/errors.h"

namespace obscal {

std::string calibrationBlockName(CalibrationBlock block) {
  switch (block) {
    case CalibrationBlock::kExtrinsicRotation:
      return "extrinsic_rotation";
    case CalibrationBlock::kExtrinsicTranslation:
      return "extrinsic_translation";
    case CalibrationBlock::kTimeOffset:
      return "time_offset";
  }
  throw InvalidArgument("calibrationBlockName: unknown block");
}

std::string calibrationBlockUnit(CalibrationBlock block) {
  switch (block) {
    case CalibrationBlock::kExtrinsicRotation:
      return "rad";
    case CalibrationBlock::kExtrinsicTranslation:
      return "m";
    case CalibrationBlock::kTimeOffset:
      return "s";
  }
  throw InvalidArgument("calibrationBlockUnit: unknown block");
}

const std::vector<CalibrationBlock>& allCalibrationBlocks() {
  static const std::vector<CalibrationBlock> kAll{CalibrationBlock::kExtrinsicRotation,
                                                  CalibrationBlock::kExtrinsicTranslation, CalibrationBlock::kTimeOffset};
  return kAll;
}

void ParameterTolerances::validate() const {
  auto check = [](double value, const char* name) {
    if (!std::isfinite(value) || value <= 0.0) {
      throw InvalidArgument(std::string("ParameterTolerances: ") + name + " must be finite and > 0, got " +
                            std::to_string(value));
    }
  };
  check(rotation_rad, "rotation_rad");
  check(translation_m, "translation_m");
  check(time_s, "time_s");
}

double ParameterTolerances::scale(ParameterKind kind) const {
  // Rates and accelerations take the tolerance per second (per second squared): the error they
  // accumulate over one second of the window.
  switch (kind) {
    case ParameterKind::kRotation:
    case ParameterKind::kAngularRate:
      return rotation_rad;
    case ParameterKind::kPosition:
    case ParameterKind::kVelocity:
    case ParameterKind::kAcceleration:
      return translation_m;
    case ParameterKind::kTime:
      return time_s;
  }
  throw InvalidArgument("ParameterTolerances::scale: unknown kind");
}

}  // namespace obscal
