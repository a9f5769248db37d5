#include "obscal/stm/se3_kinematics.h"

#include <cmath>

#include "obscal/core/errors.h"
#include "obscal/core/skew.h"

namespace obscal {

SE3 propagateSe3(const SE3& T_ab, const BodyTwist& twist, double dt_s) {
  if (!(dt_s >= 0.0) || !std::isfinite(dt_s)) throw InvalidArgument("propagateSe3: dt must be finite and >= 0");
  if (!twist.omega_ba_b.allFinite() || !twist.v_ba_b.allFinite()) {
    throw InvalidArgument("propagateSe3: body twist is not finite");
  }
  // T_dot = T varpi^ with constant varpi integrates to T Exp(varpi dt) (docs/derivations.md (D20)).
  SE3::Tangent xi;
  xi << twist.omega_ba_b * dt_s, twist.v_ba_b * dt_s;
  return T_ab * SE3::Exp(xi);
}

void se3ErrorDynamics(const SE3& T_ab, SE3::Jacobian* d_xidot_d_xi, SE3::Jacobian* d_xidot_d_w) {
  if (d_xidot_d_xi) d_xidot_d_xi->setZero();  // F_c = 0: docs/derivations.md (D20)
  if (d_xidot_d_w) {
    // phi_dot = Cbar w1 (eq. 89);  r_dot = Cbar w2 + rbar^x Cbar w1 (eq. 97).
    const Eigen::Matrix3d& C = T_ab.rotation().matrix();
    d_xidot_d_w->setZero();
    d_xidot_d_w->topLeftCorner<3, 3>() = C;
    d_xidot_d_w->bottomLeftCorner<3, 3>() = skew(T_ab.translation()) * C;
    d_xidot_d_w->bottomRightCorner<3, 3>() = C;
  }
}

SE3::Jacobian se3StateTransition() { return SE3::Jacobian::Identity(); }

SE3::Jacobian extrinsicStateTransition() { return SE3::Jacobian::Identity(); }

}  // namespace obscal
