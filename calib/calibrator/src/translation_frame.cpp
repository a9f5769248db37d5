#include "translation_frame.h"

#include <algorithm>
#include <cmath>

#include <Eigen/SVD>

#include "obscal/core/skew.h"
#include "obscal/core/so3.h"

namespace obscal::detail {

std::optional<TranslationFrameFit> translationFrameRotation(const TranslationIncrements& increments) {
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
  // The covariance from the residual scatter of the pairs kept: d_odometry - Exp(dphi) R d_global
  // ~ r + [R d_global]x dphi, so the information is sum [R b]x^T [R b]x / sigma^2.
  Eigen::Matrix3d information = Eigen::Matrix3d::Zero();
  double sum_squares = 0.0;
  std::size_t kept = 0;
  for (std::size_t k = 0; k < increments.size(); ++k) {
    if (!used[k]) continue;
    const Eigen::Vector3d b = R * increments[k].second;
    sum_squares += (increments[k].first - b).squaredNorm();
    information += skew(b).transpose() * skew(b);
    ++kept;
  }
  if (kept < 3) return std::nullopt;
  TranslationFrameFit fit;
  fit.rotation = SO3::fromMatrix(R).Log();
  fit.covariance = sum_squares / static_cast<double>(3 * kept - 3) * information.inverse();
  return fit;
}

std::optional<TranslationFrameDisagreement> translationFrameDisagreement(const TranslationIncrements& increments) {
  const std::optional<TranslationFrameFit> all = translationFrameRotation(increments);
  if (!all) return std::nullopt;
  TranslationFrameDisagreement out;
  out.angle_rad = all->rotation.norm();
  const Eigen::Vector3d axis = out.angle_rad > 0.0 ? Eigen::Vector3d(all->rotation / out.angle_rad) : Eigen::Vector3d::UnitX();
  out.angle_sd_rad = std::sqrt(axis.dot(all->covariance * axis));
  return out;
}

}  // namespace obscal::detail
