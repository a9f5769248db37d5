// A world landmark resolved in the camera frame: the 3-D part of the camera model
// (docs/derivations.md (D27)).
//
// Model (D27: the landmark in the body frame, extended with the camera extrinsic and the time shift of D21)
//   Body pose T_ab = (C_ab, r_ba_a) at body time t_k with twist (omega_ba_b, v_ba_b), camera
//   extrinsic T_bc = (C_bc, r_cb_b), landmark l_a. The image stamped t_c was taken at body time
//   t_c + tau_bc; with dt = t_c + tau_bc - t_k the body pose is shifted to first order,
//     C_s = C_ab Exp(omega dt),   r_s = r_ba_a + C_ab v dt,
//   and
//     q_b = C_s^T (l_a - r_s)            landmark in the body frame (r_b^{lb})
//     p_c = C_bc^T (q_b - r_cb_b)        landmark in the camera frame.
//   With T_bc = identity and dt = 0 this is p = C^T (l - r).
//
// Perturbations: T_ab and T_bc by the project's split left perturbation (SE3::plus), l_a and dt
//   additively; the output p_c additively. The twist is a known input, not a state.
//
// Jacobians (3x6, 3x3, 3x6, 3x1):
//   J_p_T_ab = C_bc^T [C_s^T l_a^x, -C_s^T]     (D27: written with l, not l - r, and that is
//              right for the split perturbation: the r in (l - r) moves with Exp(dphi) r, and its
//              C^T dphi^x r cancels; see D27. The shifted pose C_s, r_s is perturbed by
//              the same (dphi, dr), so the formula holds with the shift.)
//   J_p_l_a  = C_bc^T C_s^T                     (D27)
//   J_p_T_bc = [C_bc^T q_b^x, -C_bc^T]          (the body-pose block applied to the extrinsic, with q_b
//              as the "landmark")
//   J_p_dt   = C_bc^T (q_b^x omega - Exp(omega dt)^T v)   (d/d dt of q_b: Exp(-omega dt) commutes
//              with omega^x, so d C_s^T/d dt = -omega^x C_s^T; and d r_s/d dt = C_ab v).
#pragma once

#include <Eigen/Core>

#include "obscal/core/se3.h"
#include "obscal/core/body_twist.h"

namespace obscal {

struct LandmarkInCameraJacobians {
  Eigen::Matrix<double, 3, 6> J_p_T_ab;
  Eigen::Matrix3d J_p_l_a;
  Eigen::Matrix<double, 3, 6> J_p_T_bc;
  Eigen::Vector3d J_p_dt;
};

// The landmark-independent part of the model for one image (one T_ab, twist, dt and T_bc): the
// shifted pose and the rotations are computed once, each landmark then costs two rotations and,
// with Jacobians, three skew products. landmarkInCamera below is this for a single landmark.
class CameraAtShiftedPose {
 public:
  CameraAtShiftedPose(const SE3& T_ab, const BodyTwist& twist, double dt_s, const SE3& T_bc);
  // p_c of l_a as above; `J`, when given, receives the Jacobians above.
  Eigen::Vector3d landmarkInCamera(const Eigen::Vector3d& l_a, LandmarkInCameraJacobians* J = nullptr) const;

 private:
  Eigen::Matrix3d C_s_T_;   // C_s^T
  Eigen::Vector3d r_s_;     // r_s
  Eigen::Matrix3d C_bc_T_;  // C_bc^T
  Eigen::Matrix3d C_cs_T_;  // C_bc^T C_s^T
  Eigen::Vector3d r_cb_b_;
  Eigen::Vector3d omega_;
  Eigen::Vector3d C_s_T_v_a_;  // Exp(omega dt)^T v, the velocity part of dq/d dt
};

// p_c as above. `J`, when given, receives the Jacobians above.
Eigen::Vector3d landmarkInCamera(const SE3& T_ab, const BodyTwist& twist, double dt_s, const SE3& T_bc,
                                 const Eigen::Vector3d& l_a, LandmarkInCameraJacobians* J = nullptr);

}  // namespace obscal
