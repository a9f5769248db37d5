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
    // phi_dot = -Cbar db_g                                   (seed eq. 29-31)
    F.block<3, 3>(I::kPhi, I::kBiasGyro) = -C;
    // v_dot = g^x phi - vbar^x Cbar db_g - Cbar db_a          (seed eq. 43-44)
    F.block<3, 3>(I::kVelocity, I::kPhi) = skew(g_a);
    F.block<3, 3>(I::kVelocity, I::kBiasGyro) = -vC;
    F.block<3, 3>(I::kVelocity, I::kBiasAccel) = -C;
    // r_dot = dv - rbar^x Cbar db_g: from seed eq. 48, dv - (Cbar(-db_g))^x rbar = dv + (Cbar db_g)^x rbar
    // = dv - rbar^x Cbar db_g; the seed's eq. 49-52 flip this sign (docs/stm.md).
    F.block<3, 3>(I::kPosition, I::kVelocity).setIdentity();
    F.block<3, 3>(I::kPosition, I::kBiasGyro) = -rC;
  }
  if (d_xidot_d_w) {
    ImuNoiseJacobian& L = *d_xidot_d_w;
    L.setZero();
    L.block<3, 3>(I::kPhi, I::kNoiseGyro) = -C;                   // seed eq. 31
    L.block<3, 3>(I::kVelocity, I::kNoiseGyro) = -vC;             // seed eq. 43
    L.block<3, 3>(I::kVelocity, I::kNoiseAccel) = -C;             // seed eq. 43 (eq. 44 misplaces it)
    L.block<3, 3>(I::kPosition, I::kNoiseGyro) = -rC;             // corrected eq. 49 (as in F)
    L.block<3, 3>(I::kBiasGyro, I::kNoiseBiasGyro).setIdentity();    // seed eq. 20
    L.block<3, 3>(I::kBiasAccel, I::kNoiseBiasAccel).setIdentity();  // seed eq. 55-57
  }
}

}  // namespace obscal
