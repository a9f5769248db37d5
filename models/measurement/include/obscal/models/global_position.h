// Global position measurement (GPS/GNSS antenna, total-station prism): the position of sensor c in
// the world a, y = r_ca_a, with lever arm r_cb_b and time offset (docs/derivations.md (D25): the
// position rows of the global pose model).
//
// Model: with the first-order time shift of global_pose.h (dt = t_c + tau_bc - t_k),
//   y = r_s + C_s r_cb_b,   C_s = C_ab Exp(omega_ba_b dt),   r_s = r_ba_a + C_ab v_ba_b dt.
// The sensor has no orientation, so the extrinsic rotation C_bc does not enter.
// Error: additive, e = y_meas - y_pred (globalPositionError).
// Jacobians (rows e), state perturbations as in global_pose.h:
//   J_y_T_ab = [-y^x, I] (3x6),  J_y_r_cb_b = C_s (3x3, additive lever-arm perturbation),
//   J_y_dt = C_ab v - C_s r_cb_b^x omega                      (D21, for tau_bc).
#pragma once

#include <Eigen/Core>

#include "obscal/core/se3.h"
#include "obscal/core/body_twist.h"

namespace obscal {

struct GlobalPositionJacobians {
  Eigen::Matrix<double, 3, 6> J_y_T_ab;
  Eigen::Matrix3d J_y_r_cb_b;
  Eigen::Vector3d J_y_dt;
};

Eigen::Vector3d predictGlobalPosition(const SE3& T_ab, const BodyTwist& twist, double dt_s,
                                      const Eigen::Vector3d& r_cb_b, GlobalPositionJacobians* J = nullptr);

inline Eigen::Vector3d globalPositionError(const Eigen::Vector3d& measured, const Eigen::Vector3d& predicted) {
  return measured - predicted;
}

}  // namespace obscal
