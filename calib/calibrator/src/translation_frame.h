// Does the odometry's translation agree with its attitude? (docs/calibrator.md, "Odometry
// translation frame"; docs/derivations.md (D45))
//
// translationFrameRotation: given pairs of body-frame translation increments over the same
// intervals, (odometry, global sensor's body poses T_ac T_bc^-1), the rotation vector of the
// rotation R that best turns the second onto the first (Kabsch, d_odometry ~ R d_global): zero
// for consistent data, with its covariance from the scatter of the pairs about the fit. Robust:
// pairs more than 3 median residuals off the first fit (gross outliers of either stream) are left
// out of the second. nullopt with fewer than 3 pairs or when the increments do not span two
// directions (the second singular value below 5 % of the first).
//
// translationFrameDisagreement: that rotation's angle and its standard deviation along its axis.
// A frame error is taken only when it is significant (3 standard deviations): the global sensor's
// white noise alone turns 0.5 s increments by a few tenths of a degree, and a slowly varying
// misalignment of the global stream's world (its rotation drift turns the far positions,
// dphi x r) shows as a disagreement of that size too. V1_02's VIO disagrees by 5.3 deg at a
// standard deviation of 0.44 deg on its first 10 s (docs/derivations.md (D45)).
#pragma once

#include <optional>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace obscal::detail {

using TranslationIncrements = std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>>;  // (odometry, global)

struct TranslationFrameFit {
  Eigen::Vector3d rotation = Eigen::Vector3d::Zero();       // Log(R)
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();  // of the rotation vector, rad^2
};

std::optional<TranslationFrameFit> translationFrameRotation(const TranslationIncrements& increments);

struct TranslationFrameDisagreement {
  double angle_rad = 0.0;     // |rotation|
  double angle_sd_rad = 0.0;  // its standard deviation along the rotation's axis
  bool significant() const { return angle_rad > 3.0 * angle_sd_rad; }
};

std::optional<TranslationFrameDisagreement> translationFrameDisagreement(const TranslationIncrements& increments);

}  // namespace obscal::detail
