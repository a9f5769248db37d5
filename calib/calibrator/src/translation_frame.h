// Does the odometry's translation agree with its attitude? (docs/calibrator.md, "Odometry
// translation frame"; docs/derivations.md (D45))
//
// Given pairs of body-frame translation increments over the same intervals, (odometry, global
// sensor's body poses T_ac T_bc^-1), returns the angle of the rotation R that best turns the second
// onto the first (Kabsch, d_odometry ~ R d_global): zero for consistent data. Robust: pairs more
// than 3 median residuals off the first fit (gross outliers of either stream) are left out of the
// second. nullopt with fewer than 3 pairs or when the increments do not span two directions (the
// second singular value below 5 % of the first).
#pragma once

#include <optional>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace obscal::detail {

std::optional<double> translationFrameAngle(const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>>& increments);

}  // namespace obscal::detail
