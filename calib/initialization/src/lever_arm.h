// Linear least squares for y_k = r_oa_a + R_k r_cb_b, the translation part of both alignments.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace obscal::detail {

struct LeverArmSolution {
  Eigen::Vector3d r_oa_a = Eigen::Vector3d::Zero();
  Eigen::Vector3d r_cb_b = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> unobservable_directions_b;
  double rms_residual_m = 0.0;
};

// Eliminates r_oa_a = ybar - Rbar r_cb_b and solves N (I - Rbar^T Rbar) r_cb_b = sum R_k^T (y_k - ybar)
// in the eigenbasis of I - Rbar^T Rbar, leaving r_cb_b at 0 along eigenvectors whose eigenvalue is
// below min_excitation (directions the rotations do not reveal). R and y have equal, non-zero size.
LeverArmSolution solveLeverArm(const std::vector<Eigen::Matrix3d>& R, const std::vector<Eigen::Vector3d>& y,
                               double min_excitation);

}  // namespace obscal::detail
