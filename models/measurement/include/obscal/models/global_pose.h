// Global pose measurement: the pose of sensor c in the world a, y = T_ac (docs/derivations.md (D21)-(D24)).
//
// Model (D22, with the time shift of D21)
//   The body pose T_ab is known at body time t_k, with its twist (omega_ba_b, v_ba_b) there. A
//   global measurement stamped t_c was taken at body time t_c + tau_bc; with dt = t_c + tau_bc - t_k
//   the body pose is shifted to first order:
//     C_ab(t_k + dt) = C_ab Exp(omega_ba_b dt),   r_ba_a(t_k + dt) = r_ba_a + C_ab v_ba_b dt,
//   and the prediction is
//     Y1 = C_ac = C_ab(t_k + dt) C_bc,    y2 = r_ca_a = r_ba_a(t_k + dt) + C_ab(t_k + dt) r_cb_b.
//   With dt = 0 this is y = T_ab T_bc exactly.
//
// Measurement error (the perturbation of y the Jacobians refer to; D23):
//   rotation left, position additive:  Y1 = Exp(e_phi) Y1bar,  y2 = y2bar + e_r.
//   globalPoseError(measured, predicted) returns e = (Log(C_meas C_pred^T), r_meas - r_pred).
// State perturbations: T_ab and T_bc by the project's split left perturbation (SE3::plus);
//   dt (equivalently tau_bc) additively. The twist is a known input, not a state.
//
// Jacobians (6x6 and 6x1, rows (e_phi, e_r)), with C_s = C_ab Exp(omega dt), r_s = r_ba_a + C_ab v dt
// and y2 = r_s + C_s r_cb_b:
//   J_y_T_ab = [[I, 0], [-y2^x, I]]                           (D24)
//   J_y_T_bc = [[C_s, 0], [-C_s r_cb_b^x, C_s]]               (D24)
//   J_y_dt   = [C_s omega ; C_ab v - C_s r_cb_b^x omega]      (D24, see below)
// Because the twist is resolved in the body frame, a perturbation of C_ab also turns the shift
// C_ab v dt; hence y2 (with r_s) in J_y_T_ab where the source derivation, with a world-frame v, has r_ba_a.
// The two agree at dt = 0.
// The source writes these for tau_cb = -tau_bc, hence its opposite sign, and keeps a right Jacobian
// J_r(-omega tau) that is exactly identity here: Exp(omega (dt + h)) = Exp(omega dt) Exp(omega h)
// because both exponents share the axis omega. docs/derivations.md (D24) records both points.
#pragma once

#include <Eigen/Core>

#include "obscal/core/se3.h"
#include "obscal/core/body_twist.h"

namespace obscal {

using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Vector6d = Eigen::Matrix<double, 6, 1>;

struct GlobalPoseJacobians {
  Matrix6d J_y_T_ab;
  Matrix6d J_y_T_bc;
  Vector6d J_y_dt;
};

// Predicted T_ac. `J`, when given, receives the Jacobians above.
SE3 predictGlobalPose(const SE3& T_ab, const BodyTwist& twist, double dt_s, const SE3& T_bc,
                      GlobalPoseJacobians* J = nullptr);

// e = (Log(C_meas C_pred^T), r_meas - r_pred). `J_e_pred`, when given, receives de/d(predicted
// perturbation) = -blockdiag(J_r^-1(e_phi), I): exact, not only at e = 0.
Vector6d globalPoseError(const SE3& measured, const SE3& predicted, Matrix6d* J_e_pred = nullptr);

// Measurement noise of a global pose sensor: isotropic rotation (rad) and position (m) standard
// deviations, or a full covariance in the (e_phi, e_r) ordering of globalPoseError.
// Throws InvalidArgument unless the covariance is symmetric positive definite and finite.
Matrix6d globalPoseCovariance(double sigma_rotation_rad, double sigma_position_m);
void validateCovariance(const Eigen::MatrixXd& covariance, const char* what);

}  // namespace obscal
