// The local-level model (a random walk seen through white noise, docs/derivations.md (D116)) behind
// fitLocalLevel (noise_levels.h), for the fits that need more than its levels: the ratio and the
// samples it left out, the innovations that are linear in the series, the smoothed level, and the
// likelihood of a series at a given ratio.
//
// Contract
//   All series are 3-vectors per sample at increasing stamps t_s (s); `flagged` samples are left out
//   (they only move the prediction on). The filter works in units of sigma^2 with lambda = q^2 /
//   sigma^2 per second; it starts at the per-axis median of the first five kept samples with the
//   variance of one sample, except localLevelInnovations (the first kept sample, so that they are
//   linear in the series). solveLocalLevel throws InvalidArgument as fitLocalLevel does.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "obscal/calib/noise_levels.h"

namespace obscal::detail {

// The middle element (the upper one of an even count).
double medianOf(std::vector<double> values);

// The fit with what produced it: the walk-to-white ratio and the samples left out.
struct LocalLevelSolution {
  LocalLevelFit fit;
  double lambda = 0.0;
  std::vector<bool> flagged;
};

LocalLevelSolution solveLocalLevel(const std::vector<double>& t_s, const std::vector<Eigen::Vector3d>& series);

// The profile log-likelihood (sigma^2 at its maximum) of a series at the ratio lambda.
double localLevelLogLikelihood(const std::vector<double>& t_s, const std::vector<Eigen::Vector3d>& e,
                               const std::vector<bool>& flagged, double lambda);

// The local-level filter's innovations v_k and their variances F_k (in units of sigma^2) at the
// ratio lambda, started at the first kept sample with the variance of one sample so that they are
// linear in the series; left-out samples get none (zero) and only move the prediction on.
struct LocalLevelInnovations {
  std::vector<Eigen::Vector3d> v;
  std::vector<double> F;
};

LocalLevelInnovations localLevelInnovations(const std::vector<double>& t_s, const std::vector<Eigen::Vector3d>& e,
                                            const std::vector<bool>& flagged, double lambda);

// The level's smoothed estimate at every sample (Rauch-Tung-Striebel) under a solution's ratio and
// left-out samples.
std::vector<Eigen::Vector3d> smoothLocalLevel(const std::vector<double>& t_s, const std::vector<Eigen::Vector3d>& e,
                                              const LocalLevelSolution& solution);

}  // namespace obscal::detail
