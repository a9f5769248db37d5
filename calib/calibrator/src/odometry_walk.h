// The covariance of an odometry increment under the random walk of the noise levels, in the
// residual of RelativePoseCost: e = (Log(C_m C_p^T), r_m - C_m C_p^T r_p), rotation first, in the
// body frame at the increment's first keyframe i (D26, D32, docs/derivations.md (D117)).
//
// Contract
//   randomWalkCovariance(q_r, q_t, dt): the walk about the body, diag(q_r^2 dt I, q_t^2 dt I) (D32),
//   each variance at least 1e-12 so that coincident stamps keep it positive definite.
//   odometryWalkCovariance(noise, T_ab_i, dt): that, when noise.world_drift_centre_a is unset; when
//   it is set, the walk of the global world's alignment about the point c (frame a): a world step
//   (dphi, dw) ~ N(0, diag(q_r^2 dt I, q_t^2 dt I)) moves the body at (C_i, r_i) by
//   e = -(C_i^T dphi, C_i^T (dw + dphi x l)), l = r_i - c, so with L = [l]x
//     Cov(e) = dt [ q_r^2 I              q_r^2 C^T L C              ]
//                 [ q_r^2 C^T L^T C      q_t^2 I + q_r^2 C^T L L^T C ]
//   (the variance floor as above). T_ab_i is the body pose at i in frame a (its latest estimate).
#pragma once

#include "obscal/calib/noise_levels.h"
#include "obscal/core/se3.h"

namespace obscal::detail {

using Matrix6d = Eigen::Matrix<double, 6, 6>;

Matrix6d randomWalkCovariance(double q_rotation, double q_translation, double dt);
Matrix6d odometryWalkCovariance(const NoiseLevels& noise, const SE3& T_ab_i, double dt);

}  // namespace obscal::detail
