// Initial extrinsic rotation C_bc by hand-eye alignment of relative rotations.
//
// Model: C_ac(t_c) = C_ao C_ob(t_c + tau_bc) C_bc. For a pair of global stamps (t_i, t_j),
//   A = C_ob(t_i + tau)^T C_ob(t_j + tau),  B = C_ac(t_i)^T C_ac(t_j),  A C_bc = C_bc B,
// so the rotation vectors satisfy Log(A) = C_bc Log(B) (the unknown C_ao cancels). C_bc is the
// Kabsch (SVD) solution of min sum |Log(A_k) - C Log(B_k)|^2 over the pairs.
//
// Pairs: the global stream's own samples inside the overlap (t_c + tau within the local span);
//   each sample is paired with the first later one whose relative rotation reaches
//   min_pair_angle_rad (noise in Log(B) is then small relative to |Log(B)|) within
//   max_pair_interval_s; the local poses are interpolated at t + tau.
//
// What the motion determines (the reason string says which case applies):
//   rotation axes spanning >= 2 dimensions: C_bc fully determined; ok = true,
//     reason "N pairs, axis spread X, rms residual Y rad".
//   rotation about one axis only (planar motion: a ground vehicle's yaw): Log(A_k) = theta_k n_b and
//     Log(B_k) = theta_k n_c, so only C_bc n_c = n_b is determined; the angle about n_b is not, and
//     it cannot be recovered from absolute rotations either, because it trades off against C_ao
//     (C_ao C_ob Exp(alpha n_b) = C_ao Exp(alpha C_ob n_b) C_ob with C_ob n_b constant). ok = false,
//     reason "rotation about one axis only ... determined only up to a rotation about n_b = (...)";
//     C_bc then holds the minimum-angle rotation with C_bc n_c = n_b, and unobservable_axis_b holds
//     n_b, so a caller may still use it together with a prior on that angle.
//   too little rotation (fewer than min_pairs pairs reach min_pair_angle_rad): ok = false,
//     reason "too little rotation: ...".
// Weak: axes that spread only a little (axis_spread close to min_axis_spread), a wrong tau_bc
//   (relative rotations over slightly different intervals; rms_residual_rad grows).
//
// Errors: throws InvalidArgument for a non-finite tau_bc_s or invalid options.
#pragma once

#include <cstddef>
#include <string>

#include <Eigen/Core>

#include "obscal/core/so3.h"
#include "obscal/core/trajectory.h"

namespace obscal {

struct ExtrinsicRotationOptions {
  double min_pair_angle_rad = 0.2;
  double max_pair_interval_s = 2.0;
  std::size_t min_pairs = 10;
  // Second over first eigenvalue of sum Log(B) Log(B)^T; below this the axes span one dimension.
  double min_axis_spread = 1e-2;
};

struct RotationEstimate {
  bool ok = false;
  SO3 C_bc;
  double rms_residual_rad = 0.0;
  std::size_t pairs = 0;
  std::string reason;
  double axis_spread = 0.0;                                      // lambda_2 / lambda_1 (see options)
  Eigen::Vector3d unobservable_axis_b = Eigen::Vector3d::Zero();  // n_b in the one-axis case, else 0
};

RotationEstimate estimateExtrinsicRotation(const Trajectory& local_T_ob, const Trajectory& global_T_ac,
                                           double tau_bc_s, const ExtrinsicRotationOptions& options = {});

}  // namespace obscal
