// Motion types of the simulator and the geometric constraints each one satisfies.
//
// The motion types are the rows of Table 1 (odometry + global pose, docs/derivations.md), the VINS
// constant-acceleration case (D64), general motion, and planar ground-robot driving.
// A trajectory usually satisfies several constraints at once (driving straight without rotating is
// also "constant rotation" and "one-axis translation"); the observability of a calibration depends
// on all of them, so each Motion reports the complete list (Motion::constraints(), motion.h).
//
// Constraints (k_rot = Motion::rotationAxis(), k_trans = Motion::translationAxis(), unit vectors in a;
// every one holds for all t, exactly up to floating-point rounding):
//   kConstantRotation          C_ab(t) = C_ab(0), hence omega_ba_b = 0                  (Table 1 "C_bk = C_b")
//   kFixedRotationAxis         C_ab(t) k_rot = k_rot: rotation about one axis that is the
//                              same direction in a and b                                  (D50, D51)
//   kConstantAngularVelocity   omega_ba_b(t) = omega (zero included)                     (Table 1 "omega_k = omega")
//   kConstantBodyVelocity      v_ba_b(t) = C_ab^T v_ba_a = v (zero included)             (Table 1 "v_k = v")
//   kConstantWorldVelocity     v_ba_a(t) = v (zero included)
//   kOneAxisTranslation        r_ba_a(t) = f(t) k_trans: on a line through the origin of a  (Table 1 "r_bk = f(t_k) k")
//   kPlanarTranslation         k_rot^T r_ba_a(t) = const: translation in a plane normal to k_rot
//   kNoTranslation             r_ba_a(t) = 0 (so v = 0 and a = 0)                       (Table 1 "r_bk = 0, v_k = 0")
//   kConstantBodyAcceleration  a_ba_b(t) = C_ab^T a_ba_a = a (zero included)             (D64, VINS scale)
//   kConstantWorldAcceleration a_ba_a(t) = a (zero included)
// Accelerations here are kinematic (second derivative of r_ba_a), not the accelerometer's specific force.
#pragma once

#include <string>
#include <vector>

namespace obscal {
namespace simulation {

// Command-line names in brackets (motionTypeName / parseMotionType).
enum class MotionType {
  kGeneral,                                      // "general"
  kOneAxisRotation,                              // "one-axis-rotation" (3-axis translation)
  kConstantAngularAndLinearVelocity,             // "constant-angular-linear-velocity" (a helix)
  kConstantRotation,                             // "constant-rotation" (3-axis translation)
  kOneAxisTranslationWithoutRotation,            // "one-axis-translation"
  kConstantVelocityWithoutRotation,              // "constant-velocity"
  kOneAxisRotationWithoutTranslation,            // "rotation-only"
  kConstantAngularVelocityWithoutTranslation,    // "constant-angular-velocity"
  kNoMotion,                                     // "static"
  kConstantBodyAcceleration,                     // "constant-acceleration"
  kPlanar,                                       // "planar"
};

enum class Constraint {
  kConstantRotation,
  kFixedRotationAxis,
  kConstantAngularVelocity,
  kConstantBodyVelocity,
  kConstantWorldVelocity,
  kOneAxisTranslation,
  kPlanarTranslation,
  kNoTranslation,
  kConstantBodyAcceleration,
  kConstantWorldAcceleration,
};

// Every motion type, in the order of the enum.
const std::vector<MotionType>& allMotionTypes();
// Every constraint, in the order of the enum.
const std::vector<Constraint>& allConstraints();

// The command-line name, e.g. "one-axis-rotation".
std::string motionTypeName(MotionType type);
// Inverse of motionTypeName (exact match). Throws InvalidArgument naming the text and listing the
// valid names otherwise.
MotionType parseMotionType(const std::string& name);
// A one-line human description, e.g. "rotation about one fixed axis with 3-axis translation".
std::string motionTypeDescription(MotionType type);

// A short identifier, e.g. "constant-rotation", "fixed-rotation-axis".
std::string constraintName(Constraint constraint);

}  // namespace simulation
}  // namespace obscal
