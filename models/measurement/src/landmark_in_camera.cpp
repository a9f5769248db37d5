#include "obscal/models/landmark_in_camera.h"

#include "obscal/core/skew.h"
#include "time_shift.h"

namespace obscal {

CameraAtShiftedPose::CameraAtShiftedPose(const SE3& T_ab, const BodyTwist& twist, double dt_s, const SE3& T_bc) {
  const detail::ShiftedPose s = detail::shiftPose(T_ab, twist, dt_s);
  C_s_T_ = s.C_ab.matrix().transpose();
  r_s_ = s.r_ba_a;
  C_bc_T_ = T_bc.rotation().matrix().transpose();
  C_cs_T_ = C_bc_T_ * C_s_T_;
  r_cb_b_ = T_bc.translation();
  omega_ = twist.omega_ba_b;
  C_s_T_v_a_ = C_s_T_ * (T_ab.rotation().matrix() * twist.v_ba_b);
}

Eigen::Vector3d CameraAtShiftedPose::landmarkInCamera(const Eigen::Vector3d& l_a, LandmarkInCameraJacobians* J) const {
  const Eigen::Vector3d q_b = C_s_T_ * (l_a - r_s_);
  const Eigen::Vector3d p_c = C_bc_T_ * (q_b - r_cb_b_);
  if (J) {
    // docs/derivations.md (D27) for the body pose: Dq/D(phi, r) = [C^T l^x, -C^T], then p = C_bc^T q + const.
    J->J_p_T_ab.leftCols<3>() = C_cs_T_ * skew(l_a);
    J->J_p_T_ab.rightCols<3>() = -C_cs_T_;
    // D27, landmark block: C^T.
    J->J_p_l_a = C_cs_T_;
    // D27 for the extrinsic, with q_b in place of the landmark: [C_bc^T q^x, -C_bc^T].
    J->J_p_T_bc.leftCols<3>() = C_bc_T_ * skew(q_b);
    J->J_p_T_bc.rightCols<3>() = -C_bc_T_;
    // dq/d dt = -omega^x q - C_s^T C_ab v = q^x omega - Exp(omega dt)^T v  (C_s^T C_ab = Exp(omega dt)^T).
    J->J_p_dt = C_bc_T_ * (skew(q_b) * omega_ - C_s_T_v_a_);
  }
  return p_c;
}

Eigen::Vector3d landmarkInCamera(const SE3& T_ab, const BodyTwist& twist, double dt_s, const SE3& T_bc,
                                 const Eigen::Vector3d& l_a, LandmarkInCameraJacobians* J) {
  return CameraAtShiftedPose(T_ab, twist, dt_s, T_bc).landmarkInCamera(l_a, J);
}

}  // namespace obscal
