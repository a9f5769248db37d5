// Classification of a window's motion against Table 1 and the VINS cases of docs/derivations.md
// ((D50), (D62)-(D67)), with tolerances in physical units.
//
// Contract
//   classifyMotion measures how far the window is from each geometric constraint, as the error the
//   constraint would accumulate over the window, and calls the constraint satisfied when that is
//   within MotionTolerances (defaults 0.5 deg, 2 cm, like ParameterTolerances):
//     constant rotation         max_k |Log(C_0^T C_k)|                                 <= rotation_rad
//     fixed rotation axis       max_k |(1 - k k^T) Log(C_0^T C_k)|, k the principal axis  <= rotation_rad
//     constant angular velocity int |omega_b - mean| dt                                  <= rotation_rad
//     constant body velocity    int |v_b - mean| dt                                      <= translation_m
//     constant world velocity   int |v_a - mean| dt                                      <= translation_m
//     one-axis translation      max_k |(1 - k k^T)(r_k - r_0)|, k the principal direction <= translation_m
//     no translation            max_k |r_k - r_0|                                        <= translation_m
//     constant body acceleration max_k |a_b,k - mean| T^2 / 2 (a: central differences of v_a, interior samples) <= translation_m
//   The classes follow from the constraints (a window may be in several):
//     OneAxisRotation = fixed axis and not constant rotation; ConstantAngularAndLinearVelocity =
//     rotating at constant body rate with constant body OR world velocity; ConstantRotation;
//     OneAxisTranslationWithoutRotation and ConstantVelocityWithoutRotation (constant rotation,
//     moving); OneAxisRotationWithoutTranslation and ConstantAngularVelocityWithoutTranslation
//     (rotating, not moving); NoMotion (constant rotation, not moving); ConstantBodyAcceleration
//     (D64); General when none of these holds.
//   Axes and means are reported so that callers can build the analytic null vectors: rotation_axis_b
//   is the body axis k_b (C_k k_b = C_0 k_b = rotation_axis_a for all k), translation_axis_a the
//   world line direction.
// Errors: InvalidArgument for a malformed window or non-positive tolerances.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "obscal/observability/motion_sample.h"

namespace obscal {

struct MotionTolerances {
  double rotation_rad = 0.5 * 3.14159265358979323846 / 180.0;
  double translation_m = 0.02;
  void validate() const;
};

enum class MotionClass {
  kGeneral,
  kOneAxisRotation,
  kConstantAngularAndLinearVelocity,
  kConstantRotation,
  kOneAxisTranslationWithoutRotation,
  kConstantVelocityWithoutRotation,
  kOneAxisRotationWithoutTranslation,
  kConstantAngularVelocityWithoutTranslation,
  kNoMotion,
  kConstantBodyAcceleration,
  // Constant body rate and specific force of the IMU (D91): never from classifyMotion, which sees
  // poses only; classifyImuWindow (imu_null_directions.h) adds it from the IMU input.
  kConstantImuInput,
};

// snake_case identifier, e.g. "one_axis_rotation" (the JSON value of docs/degeneracy.md).
std::string motionClassName(MotionClass motion_class);
// The Table 1 wording, e.g. "1-axis rotation with 3-axis translation".
std::string motionClassDescription(MotionClass motion_class);

struct MotionConstraints {
  bool constant_rotation = false;
  bool fixed_rotation_axis = false;
  bool constant_angular_velocity = false;
  bool constant_body_velocity = false;
  bool constant_world_velocity = false;
  bool one_axis_translation = false;
  bool no_translation = false;
  bool constant_body_acceleration = false;

  Eigen::Vector3d rotation_axis_b = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d rotation_axis_a = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d translation_axis_a = Eigen::Vector3d::UnitX();
  Eigen::Vector3d mean_omega_ba_b = Eigen::Vector3d::Zero();
  Eigen::Vector3d mean_v_ba_b = Eigen::Vector3d::Zero();
  Eigen::Vector3d mean_v_ba_a = Eigen::Vector3d::Zero();
  Eigen::Vector3d mean_a_ba_b = Eigen::Vector3d::Zero();
};

struct MotionClassification {
  MotionConstraints constraints;
  std::vector<MotionClass> classes;  // in enum order; {kGeneral} when nothing else holds
  bool has(MotionClass motion_class) const;
};

MotionClassification classifyMotion(const std::vector<MotionSample>& window,
                                    const MotionTolerances& tolerances = MotionTolerances());

// The VINS cases (docs/derivations.md (D62)-(D67)) that a classification falls in: "general", "constant_acceleration",
// "constant_rotation" (the last two may both hold).
std::vector<std::string> vinsCases(const MotionClassification& classification);

}  // namespace obscal
