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

#include "obscal/calib/measurement_log.h"
#include "obscal/core/trajectory.h"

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
  // The rule that frees the frame (RelativePoseInFrameCost): more than half the rotation tolerance,
  // and significant.
  bool freesTheFrame(double rotation_tolerance_rad) const {
    return angle_rad > 0.5 * rotation_tolerance_rad && significant();
  }
};

std::optional<TranslationFrameDisagreement> translationFrameDisagreement(const TranslationIncrements& increments);

// The pairs of body-frame translation increments over ~0.5 s steps of the global measurements
// (each a GlobalMeasurement) that `local` covers at their body time t_c + tau, with the global
// sensor's body poses T_ac T_bc^-1.
template <typename Globals>
TranslationIncrements translationIncrements(const Trajectory& local, const Globals& globals, const SE3& T_bc,
                                            double tau_bc_s) {
  const Timestamp step = fromSeconds(0.5);
  const SE3 T_cb = T_bc.inverse();
  TranslationIncrements increments;
  std::optional<std::pair<SE3, SE3>> previous;  // (T_ob, T_ab) at the previous step
  Timestamp previous_t = 0;
  for (const GlobalMeasurement& m : globals) {
    if (previous && m.t_c_ns - previous_t < step) continue;
    const Timestamp t_b = m.t_c_ns + fromSeconds(tau_bc_s);
    if (!local.contains(t_b)) continue;
    const SE3 T_ob = local.poseAt(t_b);
    const SE3 T_ab = m.T_ac * T_cb;
    if (previous) {
      increments.emplace_back((previous->first.inverse() * T_ob).translation(),
                              (previous->second.inverse() * T_ab).translation());
    }
    previous = std::make_pair(T_ob, T_ab);
    previous_t = m.t_c_ns;
  }
  return increments;
}

}  // namespace obscal::detail
