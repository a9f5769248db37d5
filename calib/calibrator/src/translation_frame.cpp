#include "translation_frame.h"

#include <algorithm>

#include <Eigen/SVD>

#include "obscal/core/so3.h"

namespace obscal::detail {

std::optional<double> translationFrameAngle(const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>>& increments) {
  if (increments.size() < 3) return std::nullopt;
  std::vector<bool> used(increments.size(), true);
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  for (int pass = 0; pass < 2; ++pass) {
    Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
    for (std::size_t k = 0; k < increments.size(); ++k) {
      if (used[k]) M += increments[k].first * increments[k].second.transpose();
    }
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
    if (!(svd.singularValues()(1) > 0.05 * svd.singularValues()(0))) return std::nullopt;
    Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
    D(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1.0 : 1.0;
    R = svd.matrixU() * D * svd.matrixV().transpose();
    std::vector<double> residuals;
    for (const auto& [d_odometry, d_global] : increments) residuals.push_back((d_odometry - R * d_global).norm());
    std::vector<double> sorted = residuals;
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
    const double median = sorted[sorted.size() / 2];
    for (std::size_t k = 0; k < increments.size(); ++k) used[k] = residuals[k] <= 3.0 * median;
  }
  return SO3::fromMatrix(R).Log().norm();
}

}  // namespace obscal::detail
