// Where the odometry's walk turns (docs/derivations.md (D117)): about the body, or about a fixed
// point of the global world, from the position discrepancy of a pose sensor's keyframes.
//
// Contract
//   walkCentre(t_s, s, phi, x): s_k the sensor's measured position against its prediction x_k (frame
//   a), the smoothed rotation walk phi_k's turn at x_k taken out. About the body the walk's steps
//   turn the path from each keyframe on: s_k + sum_{i<=k} dphi_i x x_i is the translation walk;
//   about a fixed point c: s_k + phi_k x c. The point is the generalised least-squares solution under
//   the local-level model beside a prior at the path's centroid (its covariance the inverse normal
//   matrix), taken when allow_point and its series' likelihood is larger by more than 3 (Akaike's
//   rule for its three coordinates). `translation` is the local-level fit of the chosen series: the
//   pose sensor's translation levels either way. All four series have one sample per stamp.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "obscal/calib/noise_levels.h"

namespace obscal::detail {

struct WalkFit {
  std::optional<DriftCentre> centre_a;
  LocalLevelFit translation;  // about the centre; unset centre: about the body
};

WalkFit walkCentre(const std::vector<double>& t_s, const std::vector<Eigen::Vector3d>& s,
                   const std::vector<Eigen::Vector3d>& phi, const std::vector<Eigen::Vector3d>& x, bool allow_point);

}  // namespace obscal::detail
