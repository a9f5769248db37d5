#include "obscal/models/landmark_in_camera.h"

#include "obscal/core/skew.h"
#include "time_shift.h"

namespace obscal {

Eigen::Vector3d landmarkInCamera(const SE3& T_ab, const BodyTwist& twist, double dt_s, const SE3& T_bc,
                                 const Eigen::Vector3d& l_a, LandmarkInCameraJacobians* J) {
  const detail::ShiftedPose s = detail::shiftPose(T_ab, twist, dt_s);
  const Eigen::Matrix3d C_s_T = s.C_ab.matrix().transpose();
  const Eigen::Matrix3d C_bc_T = T_bc.rotation().matrix().transpose();
  const Eigen::Vector3d q_b = C_s_T * (l_a - s.r_ba_a);
  const Eigen::Vector3d p_c = C_bc_T * (q_b - T_bc.translation());
  if (J) {
    const Eigen::Matrix3d C_cs_T = C_bc_T * C_s_T;
    // docs/derivations.md (D27) for the body pose: Dq/D(phi, r) = [C^T l^x, -C^T], then p = C_bc^T q + const.
    J->J_p_T_ab.leftCols<3>() = C_cs_T * skew(l_a);
    J->J_p_T_ab.rightCols<3>() = -C_cs_T;
    // D27, landmark block: C^T.
    J->J_p_l_a = C_cs_T;
    // D27 for the extrinsic, with q_b in place of the landmark: [C_bc^T q^x, -C_bc^T].
    J->J_p_T_bc.leftCols<3>() = C_bc_T * skew(q_b);
    J->J_p_T_bc.rightCols<3>() = -C_bc_T;
    // dq/d dt = -omega^x q - C_s^T C_ab v = q^x omega - Exp(omega dt)^T v  (C_s^T C_ab = Exp(omega dt)^T).
    J->J_p_dt = C_bc_T * (skew(q_b) * twist.omega_ba_b - C_s_T * (T_ab.rotation().matrix() * twist.v_ba_b));
  }
  return p_c;
}

}  // namespace obscal
