// Observability systems of local odometry (SE(3)) with a global pose sensor (configuration A,
// docs/derivations.md (D47)) and with a global position sensor (configuration B, GPS, D47).
//
// State (columns), all perturbations as in global_pose.h / global_position.h:
//   A: body pose error at the window start (dphi_b, dr_b) | extrinsic T_bc (dphi_c, dr_c) | tau_bc
//      (13 columns);
//   B: body pose error (dphi_b, dr_b) | lever arm r_cb_b (additive) | tau_bc (10 columns).
// The odometry is the process model: the SE(3) STM of the left-perturbed pose error is the identity
// (D20), so the block row of sample k is the measurement Jacobian itself,
//   A: M_k = [J_y_T_ab, J_y_T_bc, J_y_dt]        (D24),
//   B: M_k = [J_y_T_ab, J_y_r_cb_b, J_y_dt]      (D25),
// from predictGlobalPose / predictGlobalPosition at the sample's pose and twist with dt = tau_bc
// (their Jacobians wrt dt equal those wrt tau_bc). One global measurement per sample.
// With the default OdometryNoise (zero) the odometry is not noisy (the relative motion is taken as
// exact); the information is that of the global sensor, whose noise whitens the rows:
// (rotation_rad, position_m) for A, position_m for B.
//
// Odometry noise (OdometryNoise with both levels > 0; docs/derivations.md (D76)): the odometry as the
// calibrator models it (calib/calibrator: a random walk, the increment between samples k and k+1 has
// the standard deviations q_rot sqrt(dt_k), q_trans sqrt(dt_k) in relativePoseError's split form).
// Then every sample has its own body pose error eps_k = (dphi_k, dr_k), perturbing the pose as
// (Exp(dphi_k) C_k, r_k + dr_k) (position additive, so that the rows stay well scaled far from the
// window origin), tied to the next by the increment rows (odometryIncrementJacobians) and seen by
// the global rows C_k S_k with S_k = [[I, 0], [r_k^x, I]] (the split perturbation's dr = dr_k - r_k^x dphi_k);
// eps_0 = the window-start error of the exact system (r_0 = 0). The errors eps_1..eps_{n-1} are nuisance
// states, eliminated sample by sample in square-root form (schurComplementSqrt, Householder QR): the
// returned system has the exact system's 13 (A) / 10 (B) columns and at most that many rows, already
// whitened (row_sigma = 1): its Gram matrix is the marginal Fisher information of (eps_0, calibration).
// The odometry rows only constrain differences eps_{k+1} - eps_k (through an invertible block), so the
// structural nullspace is the exact system's (every eps_k equal to eps_0): the noise removes
// information, never adds a calibration direction. Time O(n), memory O(1) beyond the window.
//
// World origin: positions are taken relative to the first sample's position, i.e. the body pose
// error is parametrised at a world frame placed at the window start (the linearisation is about
// the state at t_0, so quantities at t_0 may define the frame; docs/derivations.md (D47)). This keeps
// the rotation columns -(y^x) well scaled for data far from the world origin (UTM, map frames); it
// changes no calibration result.
//
// Errors: InvalidArgument for a malformed window (validateWindow), non-finite nominal values,
// global noise that is not finite and > 0, or odometry noise that is neither both zero nor both
// finite and > 0.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "obscal/core/se3.h"
#include "obscal/models/global_pose.h"  // Matrix6d
#include "obscal/observability/motion_sample.h"
#include "obscal/observability/observability_system.h"

namespace obscal {

struct GlobalPoseNoise {
  double rotation_rad = 0.01;
  double position_m = 0.01;
};

// The weak prior on the odometry's scale error a and its drift b per minute (docs/derivations.md
// (D33)): the calibrator's (calib/calibrator/src/sliding_window.cpp), and the degeneracy checker's
// when the scale is unknown (OdometryNoise::scale_estimated), which must weigh the data alike.
struct OdometryScalePrior {
  static constexpr double kErrorSigma = 0.2;
  static constexpr double kDriftSigmaPerMin = 0.2;
};

// The odometry's random walk, in the units of CalibratorOptions::local_*_noise_*_per_sqrt_s. Both zero
// (the default): exact odometry.
struct OdometryNoise {
  double rotation_rad_per_sqrt_s = 0.0;
  double translation_m_per_sqrt_s = 0.0;
  // With modelled noise: the odometry's scale and its drift are unknown, as the calibrator
  // estimates them by default (CalibratorOptions::odometry_scale; docs/derivations.md (D33)), two
  // nuisance columns eliminated with the calibrator's weak prior on them. Exact odometry (both
  // levels zero) is exact in scale too.
  bool scale_estimated = false;

  bool modelled() const { return rotation_rad_per_sqrt_s > 0.0 || translation_m_per_sqrt_s > 0.0; }
  // InvalidArgument unless both are zero or both finite and > 0.
  void validate() const;
};

// Jacobians of the increment error e = y_meas [-] (T_k^-1 T_k+1) (relativePoseError, rows (e_phi, e_r))
// at e = 0 with respect to the position-additive pose errors eps_k, eps_k+1 (D76):
//   J_e_eps_k  =  blockdiag(C_k^T, C_k^T)
//   J_e_eps_k1 = -blockdiag(C_k^T, C_k^T) [[I, 0], [(r_k+1 - r_k)^x, I]]
// (-Ad(T_k^-1) S_k+1 and Ad(T_k^-1) S_k with the relative-pose model's J_y_T = -+Ad(T_k^-1), D26).
struct IncrementJacobians {
  Matrix6d J_e_eps_k;
  Matrix6d J_e_eps_k1;
};
IncrementJacobians odometryIncrementJacobians(const SE3& T_ab_k, const SE3& T_ab_k1);

// Configuration A.
ObservabilitySystem buildGlobalPoseSystem(const std::vector<MotionSample>& window, const SE3& T_bc, double tau_bc_s,
                                          const GlobalPoseNoise& noise, const OdometryNoise& odometry = OdometryNoise());

// Configuration B.
ObservabilitySystem buildGlobalPositionSystem(const std::vector<MotionSample>& window, const Eigen::Vector3d& r_cb_b,
                                              double tau_bc_s, double position_sigma_m,
                                              const OdometryNoise& odometry = OdometryNoise());

}  // namespace obscal
