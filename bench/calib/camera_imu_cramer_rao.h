// The Cramer-Rao bound of a camera-IMU calibration (issue 14), from the calibrator's own factor
// model evaluated at the TRUE state, independent of any estimator.
//
// Contract
//   cameraImuCramerRao(recording, images, options) builds one keyframe per image (body time
//   t_k = t_c + tau_bc, the true state there: pose, world velocity, the IMU's true biases), and
//   evaluates at the truth
//     TargetCornersAtVelocityCost per image (the keyframe's pose and velocity, T_bc, tau_bc),
//     ImuPreintegrationCost between consecutive keyframes (the samples between them preintegrated
//       at the true biases of the first, as the calibrator's IMU stream does: each sample interval
//       clipped to the keyframes and held at its midpoint's interpolated sample), gravity tilt 0
//       about the true gravity direction,
//     the calibrator's weak prior on the first keyframe's biases (0.1 rad/s, 1 m/s^2),
//   stacks the Fisher information J^T J of their whitened residuals in tangent coordinates (pose
//   blocks through Se3Manifold::PlusJacobian) over the nuisances (per keyframe pose 6, velocity 3,
//   biases 6; gravity tilt 2) and the calibration, takes the Schur complement onto the calibration
//   (core/schur_complement.h) and returns its inverse: the 7x7 bound in the calibrator's covariance
//   tangent (dphi_bc, dr_cb_b split, dtau) (calibration_result.h). The pixel noise and IMU densities
//   are options' (target_camera->pixel_sigma_px, imu_noise); the image corners only say which
//   corners each image sees (their measured pixels do not enter the Jacobians).
//   Throws InvalidArgument (from the costs) for an image without corners.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "camera_imu_case.h"

namespace obscal::bench {

Eigen::Matrix<double, 7, 7> cameraImuCramerRao(const simulation::CameraImuRecording& recording,
                                               const std::vector<ProjectedImage>& images,
                                               const CalibratorOptions& options);

}  // namespace obscal::bench
