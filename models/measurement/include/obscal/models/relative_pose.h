// Relative pose measurement: the odometry increment between two body poses, y = T_{b_i b_j}.
//
// Model (docs/derivations.md (D26))
//   y = T_ab_i^{-1} T_ab_j = (C_i^T C_j, C_i^T (r_j - r_i)),
//   with T_ab_i = (C_i, r_i) the body pose at t_i and T_ab_j = (C_j, r_j) at t_j.
//
// Measurement error: the project's split SE3 perturbation of the output,
//   e = y_meas.minus(y_pred) = (Log(C_m C_p^T), r_m - C_m C_p^T r_p)     (SE3::minus),
//   so y_meas = y_pred.plus(e). Unlike globalPoseError (position additive), the position part is the
//   split form, because odometry noise is naturally expressed in that form.
// State perturbations: T_ab_i and T_ab_j by the split left perturbation (SE3::plus); the output y
//   likewise. The Jacobians equal the usual ones for Exp(xi) T because the two agree to first order:
//   J_y_T_i = -Ad(T_i^{-1}) = [[-C_i^T, 0], [C_i^T r_i^x, -C_i^T]]    (SE3::inverse, then compose)
//   J_y_T_j =  Ad(T_i^{-1}) = [[ C_i^T, 0], [-C_i^T r_i^x,  C_i^T]]
//   J_e_pred = [[-J_r^{-1}(e_phi), 0], [0, -C_m C_p^T]]               exact at any e, not only e = 0:
//     e_phi = Log(Exp(e_phi) Exp(-d_phi)) and e_r = r_m - C_m C_p^T Exp(-d_phi) (d_r + Exp(d_phi) r_p).
// Memory layout of RelativePoseJacobians: two Eigen 6x6 matrices (rows and columns (phi, r)).
#pragma once

#include <Eigen/Core>

#include "obscal/core/se3.h"
#include "obscal/models/global_pose.h"

namespace obscal {

struct RelativePoseJacobians {
  Matrix6d J_y_T_i;
  Matrix6d J_y_T_j;
};

// Predicted T_{b_i b_j}. `J`, when given, receives the Jacobians above.
SE3 predictRelativePose(const SE3& T_ab_i, const SE3& T_ab_j, RelativePoseJacobians* J = nullptr);

// e = measured.minus(predicted); `J_e_pred`, when given, receives de/d(predicted perturbation).
Vector6d relativePoseError(const SE3& measured, const SE3& predicted, Matrix6d* J_e_pred = nullptr);

// Noise of the increment in the (e_phi, e_r) ordering of relativePoseError: isotropic rotation (rad)
// and position (m) standard deviations, or a full covariance. Throws InvalidArgument unless the
// result is symmetric positive definite and finite (validateCovariance).
Matrix6d relativePoseCovariance(double sigma_rotation_rad, double sigma_position_m);
Matrix6d relativePoseCovariance(const Matrix6d& covariance);

}  // namespace obscal
