// The Ceres factor of one image of a calibration target, seen by the camera c on an IMU keyframe
// (docs/derivations.md (D110)), with analytic Jacobians.
//
// Frames: the world a is the target frame t, the body b the IMU, the sensor c the camera; a corner's
// landmark is its position in the target frame (CalibrationTarget::corner).
//
// Parameter blocks (memory layout as cost_functions.h; the layout of GlobalPoseAtVelocityCost):
//   0 T_ab_k   7 doubles (q_xyzw, r_ba_a), Se3Manifold (split left perturbation)
//   1 v_ba_a_k 3 doubles, Euclidean, the keyframe's velocity in the world (target) frame
//   2 T_bc     7 doubles, Se3Manifold
//   3 tau_bc   1 double, seconds (t_b = t_c + tau_bc)
//
// Residual: 2 per corner, in the order of the corners given, r_i = W (y_meas,i - y_pred,i) with
//   W^T W = R^-1 (R the image's 2x2 pixel covariance, the same for all its corners), and
//   y_pred,i = camera.project(p_c,i) (D29) of the corner in the camera frame at the image's body
//   time t_c + tau_bc, shifted to first order from the keyframe (t_k) as GlobalPoseAtVelocityCost
//   shifts the pose (D109): dt = (t_c - t_k) + tau_bc, C_s = C_ab Exp(omega dt), r_s = r_ba_a + v_ba_a dt,
//   p_c,i = C_bc^T (C_s^T (l_i - r_s) - r_cb_b)   (landmarkInCamera with v_ba_b = C_ab^T v_ba_a, D27).
//   omega is the keyframe's rate (gyro less bias), given at construction.
// Jacobians (D110): those of predictPixel (D27-D29), negated for e = y_meas - y_pred, with the
//   attitude column corrected for the shift that does not turn with the attitude,
//   d y / d dphi_ab += (d y / d dr_ab) (v_ba_a dt)^x, and d y / d v_ba_a = (d y / d dr_ab) dt.
//   test/calib/target_corners_cost_test.cpp checks all four against central differences.
//
// Corners that cannot be projected at the evaluated state (p_c,3 <= PinholeCamera::kMinDepth:
// behind the camera, in its plane) give a zero residual and zero Jacobian rows: they carry no
// information at that point. The cost is then discontinuous there (the corner's contribution drops
// out), so a state should be initialised with the target in front of the camera (target_pose.h).
// Evaluate returns false (Ceres rejects the step) when a parameter is not finite.
// A Ceres loss function acts on the whole image (the sum of its squared residuals), not per corner.
//
// Errors (construction): InvalidArgument for an empty corner list, a non-finite pixel, a corner id
// listed twice, or a covariance that is not symmetric positive definite; OutOfRange for a corner id
// the target does not have.
#pragma once

#include <optional>
#include <vector>

#include <ceres/cost_function.h>

#include <Eigen/Core>

#include "obscal/core/time.h"
#include "obscal/models/calibration_target.h"
#include "obscal/models/corner_observation.h"
#include "obscal/models/pinhole_camera.h"

namespace obscal {

class TargetCornersAtVelocityCost final : public ceres::CostFunction {
 public:
  // pixel_covariance: R, 2x2 (imageNoiseCovariance(sigma) for an isotropic sigma).
  TargetCornersAtVelocityCost(const PinholeCamera& camera, const CalibrationTarget& target,
                              const std::vector<CornerObservation>& corners, const Eigen::Matrix2d& pixel_covariance,
                              const Eigen::Vector3d& omega_ba_b, Timestamp t_c_ns, Timestamp t_k_ns);

  bool Evaluate(const double* const* parameters, double* residuals, double** jacobians) const override;

  // The pixel errors y_meas,i - y_pred,i (not whitened) at the blocks `parameters` (layout above), in
  // the order of the corners; std::nullopt for a corner that cannot be projected there. For
  // reprojection statistics (reprojection_statistics.h).
  std::vector<std::optional<Eigen::Vector2d>> pixelErrors(const double* const* parameters) const;

  int cornerCount() const { return static_cast<int>(landmarks_a_.size()); }
  const Eigen::Matrix2d& pixelCovariance() const { return pixel_covariance_; }

 private:
  PinholeCamera camera_;
  std::vector<Eigen::Vector3d> landmarks_a_;  // corner positions in the target frame, in the corners' order
  std::vector<Eigen::Vector2d> measured_;     // their pixels
  Eigen::Matrix2d pixel_covariance_;
  Eigen::Matrix2d sqrt_information_;  // W, upper triangular
  Eigen::Vector3d omega_;
  double stamp_gap_s_;  // t_c - t_k
};

}  // namespace obscal
