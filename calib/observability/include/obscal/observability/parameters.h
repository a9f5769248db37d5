// The columns of an observability matrix: named parameter blocks, their physical units, and the
// user tolerances that give those units a scale.
//
// Contract
//   Every column of an ObservabilitySystem belongs to exactly one ParameterBlock. A block's kind
//   fixes its unit (rad, m, m/s, rad/s, m/s^2, s); its column scale is the user tolerance of that
//   unit (ParameterTolerances::scale), so that one unit of a scaled column is "one tolerance" of the
//   parameter: rotation_rad for angles, translation_m for lengths, time_s for the time offset, and
//   the same tolerances per second (per second squared) for rates (accelerations).
//   Calibration blocks carry which CalibrationBlock they are; the others are nuisance states
//   (body pose at the window start, IMU velocity and biases, landmarks) that are marginalised.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace obscal {

enum class CalibrationBlock { kExtrinsicRotation, kExtrinsicTranslation, kTimeOffset };

// "extrinsic_rotation", "extrinsic_translation", "time_offset" (the JSON keys of docs/degeneracy.md).
std::string calibrationBlockName(CalibrationBlock block);
// The block's SI unit: "rad", "m", "s".
std::string calibrationBlockUnit(CalibrationBlock block);
const std::vector<CalibrationBlock>& allCalibrationBlocks();

enum class ParameterKind { kRotation, kPosition, kVelocity, kAngularRate, kAcceleration, kTime };

// Tolerances in physical units (defaults: 0.5 deg, 2 cm, 2 ms). A calibration direction whose
// posterior standard deviation exceeds its tolerance is weakly observable. Throws InvalidArgument
// from validate() unless all are finite and > 0.
struct ParameterTolerances {
  double rotation_rad = 0.5 * 3.14159265358979323846 / 180.0;
  double translation_m = 0.02;
  double time_s = 0.002;

  void validate() const;
  double scale(ParameterKind kind) const;
};

struct ParameterBlock {
  std::string name;  // e.g. "body_rotation", "extrinsic_translation", "landmark_3"
  int offset = 0;
  int size = 0;
  ParameterKind kind = ParameterKind::kRotation;
  std::optional<CalibrationBlock> calibration;  // empty for nuisance states
};

}  // namespace obscal
