// The first-order time shift of a body pose by its twist, shared by the global models
// (docs/derivations.md (D21)).
#pragma once

#include "obscal/core/se3.h"
#include "obscal/core/skew.h"
#include "obscal/core/body_twist.h"

namespace obscal::detail {

struct ShiftedPose {
  SO3 C_ab;                // C_ab Exp(omega dt)
  Eigen::Vector3d r_ba_a;  // r_ba_a + C_ab v dt
};

inline ShiftedPose shiftPose(const SE3& T_ab, const BodyTwist& twist, double dt_s) {
  return {T_ab.rotation() * SO3::Exp(twist.omega_ba_b * dt_s),
          T_ab.translation() + T_ab.rotation().matrix() * twist.v_ba_b * dt_s};
}

// d/d dt of r_s + C_s r_cb_b: C_ab v + C_s omega^x r_cb_b = C_ab v - C_s r_cb_b^x omega (D21).
inline Eigen::Vector3d shiftedLeverArmRate(const SE3& T_ab, const BodyTwist& twist, const Eigen::Matrix3d& C_s,
                                           const Eigen::Vector3d& r_cb_b) {
  return T_ab.rotation().matrix() * twist.v_ba_b - C_s * skew(r_cb_b) * twist.omega_ba_b;
}

}  // namespace obscal::detail
