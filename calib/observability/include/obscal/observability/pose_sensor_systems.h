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
// Odometry noise is not modelled (the relative motion is taken as exact); the information is that of
// the global sensor, whose noise whitens the rows: (rotation_rad, position_m) for A, position_m for B.
//
// World origin: positions are taken relative to the first sample's position, i.e. the body pose
// error is parametrised at a world frame placed at the window start (the linearisation is about
// the state at t_0, so quantities at t_0 may define the frame; docs/derivations.md (D47)). This keeps
// the rotation columns -(y^x) well scaled for data far from the world origin (UTM, map frames); it
// changes no calibration result.
//
// Errors: InvalidArgument for a malformed window (validateWindow), non-finite nominal values, or
// noise that is not finite and > 0.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "obscal/core/se3.h"
#include "obscal/observability/motion_sample.h"
#include "obscal/observability/observability_system.h"

namespace obscal {

struct GlobalPoseNoise {
  double rotation_rad = 0.01;
  double position_m = 0.01;
};

// Configuration A.
ObservabilitySystem buildGlobalPoseSystem(const std::vector<MotionSample>& window, const SE3& T_bc, double tau_bc_s,
                                          const GlobalPoseNoise& noise);

// Configuration B.
ObservabilitySystem buildGlobalPositionSystem(const std::vector<MotionSample>& window, const Eigen::Vector3d& r_cb_b,
                                              double tau_bc_s, double position_sigma_m);

}  // namespace obscal
