#include "lever_arm.h"

#include <cmath>

#include <Eigen/Eigenvalues>

namespace obscal::detail {

LeverArmSolution solveLeverArm(const std::vector<Eigen::Matrix3d>& R, const std::vector<Eigen::Vector3d>& y,
                               double min_excitation) {
  const double n = static_cast<double>(R.size());
  Eigen::Matrix3d R_mean = Eigen::Matrix3d::Zero();
  Eigen::Vector3d y_mean = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < R.size(); ++k) {
    R_mean += R[k] / n;
    y_mean += y[k] / n;
  }
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < R.size(); ++k) rhs += R[k].transpose() * (y[k] - y_mean) / n;
  const Eigen::Matrix3d excitation = Eigen::Matrix3d::Identity() - R_mean.transpose() * R_mean;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(excitation);

  LeverArmSolution s;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d e = eig.eigenvectors().col(i);
    if (eig.eigenvalues()(i) < min_excitation) {
      s.unobservable_directions_b.push_back(e);
    } else {
      s.r_cb_b += e * (e.dot(rhs) / eig.eigenvalues()(i));
    }
  }
  s.r_oa_a = y_mean - R_mean * s.r_cb_b;
  double sq = 0.0;
  for (std::size_t k = 0; k < R.size(); ++k) sq += (y[k] - s.r_oa_a - R[k] * s.r_cb_b).squaredNorm();
  s.rms_residual_m = std::sqrt(sq / n);
  return s;
}

}  // namespace obscal::detail
