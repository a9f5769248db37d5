#include "obscal/models/global_position.h"

#include "obscal/core/skew.h"
#include "time_shift.h"

namespace obscal {

Eigen::Vector3d predictGlobalPosition(const SE3& T_ab, const BodyTwist& twist, double dt_s,
                                      const Eigen::Vector3d& r_cb_b, GlobalPositionJacobians* J) {
  const detail::ShiftedPose s = detail::shiftPose(T_ab, twist, dt_s);
  const Eigen::Matrix3d& C_s = s.C_ab.matrix();
  const Eigen::Vector3d y = s.r_ba_a + C_s * r_cb_b;
  if (J) {
    // docs/derivations.md (D25): the position rows of (D24), with the shifted pose.
    J->J_y_T_ab.leftCols<3>() = -skew(y);
    J->J_y_T_ab.rightCols<3>().setIdentity();
    J->J_y_r_cb_b = C_s;
    J->J_y_dt = detail::shiftedLeverArmRate(T_ab, twist, C_s, r_cb_b);
  }
  return y;
}

}  // namespace obscal
