// Initial world alignment T_ao and extrinsic translation r_cb_b (lever arm) by least squares.
//
// Model (global sample stamped t, local interpolated at t + tau_bc):
//   r_ca_a(t) = r_oa_a + C_ao (r_bo_o(t + tau) + C_ob(t + tau) r_cb_b).
// Pose sensor (estimateAlignmentAndTranslation): C_ao is the chordal mean of C_ac C_bc^T C_ob^T
//   (projected onto SO(3) by SVD); then the model is linear in (r_oa_a, r_cb_b).
// Position sensor (estimateAlignmentAndLeverArm): C_ao and r_oa_a from aligning the points
//   r_bo_o + C_ob r_cb_b with r_ca_a (Kabsch without scale), then linear least squares for
//   (r_oa_a, r_cb_b) given C_ao, alternated until r_cb_b changes by less than 1e-9 m (each step
//   lowers the same cost). The first alignment uses r_cb_b = 0. T_bc's rotation is identity.
//
// Lever-arm observability: eliminating r_oa_a leaves N (I - Rbar^T Rbar) r_cb_b = sum R_k^T (y_k -
//   ybar), R_k = C_ao C_ob(t_k + tau). Eigen-directions e of (I - Rbar^T Rbar) (in b) with eigenvalue
//   below min_lever_arm_excitation are not determined by the motion (rotation about one axis leaves
//   r_cb_b along that axis unobservable; no rotation leaves all of r_cb_b unobservable). Their
//   component of r_cb_b is set to 0, the directions are listed in unobservable_directions_b, and
//   the reason says so; ok stays true because the rest is a valid initial value (the calibrator
//   should hold those components with a prior).
// Refusals (ok = false): "too few samples ..." (fewer than min_samples global samples overlap the
//   local span at tau); for positions, "positions span less than 2 dimensions ..." (straight-line
//   motion leaves C_ao free about the line).
// Weak: little rotation (lever arm poorly conditioned, see excitation), a wrong C_bc or tau
//   (rms_residual_m grows), small trajectories relative to the position noise (C_ao for GPS).
//
// Errors: throws InvalidArgument for a non-finite tau_bc_s, an empty position list or invalid options.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "obscal/core/se3.h"
#include "obscal/core/trajectory.h"

namespace obscal {

struct AlignmentOptions {
  std::size_t min_samples = 20;
  double min_lever_arm_excitation = 1e-2;  // eigenvalue of I - Rbar^T Rbar, dimensionless in [0, 1]
  double min_secondary_spread_m = 0.1;     // positions only: rms spread across the main direction
  std::size_t max_iterations = 100;        // positions only
};

struct AlignmentEstimate {
  bool ok = false;
  SE3 T_ao;
  SE3 T_bc;
  double rms_residual_m = 0.0;
  std::string reason;
  std::size_t samples = 0;
  std::vector<Eigen::Vector3d> unobservable_directions_b;  // unit vectors in b, r_cb_b set to 0 along them
};

AlignmentEstimate estimateAlignmentAndTranslation(const Trajectory& local_T_ob, const Trajectory& global_T_ac,
                                                  double tau_bc_s, const SO3& C_bc,
                                                  const AlignmentOptions& options = {});

AlignmentEstimate estimateAlignmentAndLeverArm(const Trajectory& local_T_ob,
                                               const std::vector<StampedPosition>& global_r_ca_a, double tau_bc_s,
                                               const AlignmentOptions& options = {});

}  // namespace obscal
