#include "obscal/stm/imu_error_dynamics.h"

#include "obscal/core/skew.h"

namespace obscal {

void imuErrorDynamics(const ImuState& x, const Eigen::Vector3d& g_a, ImuErrorMatrix* d_xidot_d_xi,
                      ImuNoiseJacobian* d_xidot_d_w) {
  using I = ImuIndex;
  const Eigen::Matrix3d& C = x.C_ab().matrix();
  const Eigen::Matrix3d vC = skew(x.v_ba_a()) * C;
  const Eigen::Matrix3d rC = skew(x.r_ba_a()) * C;
  if (d_xidot_d_xi) {
    ImuErrorMatrix& F = *d_xidot_d_xi;
    F.setZero();
    // docs/derivations.md (D16), row by row:
    // phi_dot = -Cbar db_g
    F.block<3, 3>(I::kPhi, I::kBiasGyro) = -C;
    // v_dot = g^x phi - vbar^x Cbar db_g - Cbar db_a
    F.block<3, 3>(I::kVelocity, I::kPhi) = skew(g_a);
    F.block<3, 3>(I::kVelocity, I::kBiasGyro) = -vC;
    F.block<3, 3>(I::kVelocity, I::kBiasAccel) = -C;
    // r_dot = dv - rbar^x Cbar db_g: from r = dr + Exp(phi) rbar, dv - (Cbar(-db_g))^x rbar = dv + (Cbar db_g)^x rbar
    // = dv - rbar^x Cbar db_g; the source derivation flips this sign (docs/derivations.md (D16), difference 1).
    F.block<3, 3>(I::kPosition, I::kVelocity).setIdentity();
    F.block<3, 3>(I::kPosition, I::kBiasGyro) = -rC;
  }
  if (d_xidot_d_w) {
    ImuNoiseJacobian& L = *d_xidot_d_w;
    L.setZero();
    // docs/derivations.md (D16); the noise enters where the readings do (D14).
    L.block<3, 3>(I::kPhi, I::kNoiseGyro) = -C;
    L.block<3, 3>(I::kVelocity, I::kNoiseGyro) = -vC;
    L.block<3, 3>(I::kVelocity, I::kNoiseAccel) = -C;             // under w_a, not w_ba (D16, difference 3)
    L.block<3, 3>(I::kPosition, I::kNoiseGyro) = -rC;             // sign as in F (D16, difference 2)
    L.block<3, 3>(I::kBiasGyro, I::kNoiseBiasGyro).setIdentity();    // b_g_dot = w_bg
    L.block<3, 3>(I::kBiasAccel, I::kNoiseBiasAccel).setIdentity();  // b_a_dot = w_ba
  }
}

}  // namespace obscal
