// The simulated camera-IMU recordings of camera_imu_bench (issue 14): target_motion.h's wave with its
// IMU stream (camera_imu_scenario.h), and per image the corners in view projected at the camera's
// true pose with Gaussian pixel noise (no rendering), as the calibrator takes them.
//
// Contract
//   projectedImages(recording, pixel_sigma_px, seed): for every frame, the corners in view with
//   independent N(0, sigma^2) noise per pixel coordinate (std::mt19937 from seed); frames with fewer
//   than kMinCornersPerImage corners are left out (the same images for every sigma and seed, so the
//   Cramer-Rao bound and the runs see one set of images).
//   calibratorOptions(sim, pixel_sigma_px): the calibrator against the simulation's camera and
//   target, with its noise levels (pixel sigma, the IMU's densities), not estimated from data.
//   calibrate(...) replays IMU and images in time order and returns the estimate.
#pragma once

#include <cstdint>
#include <vector>

#include "obscal/calib/calibrator.h"
#include "obscal/simulation/camera_imu_scenario.h"

namespace obscal::bench {

constexpr int kMinCornersPerImage = 20;

struct ProjectedImage {
  std::size_t frame = 0;
  Timestamp t_c_ns = 0;
  std::vector<CornerObservation> corners;
};

simulation::CameraImuOptions cameraImuOptions(double duration_s, std::uint32_t seed);

std::vector<ProjectedImage> projectedImages(const simulation::CameraImuRecording& recording, double pixel_sigma_px,
                                            std::uint32_t seed);

CalibratorOptions calibratorOptions(const simulation::CameraImuOptions& sim, double pixel_sigma_px);

CalibrationEstimate calibrate(const simulation::CameraImuRecording& recording,
                              const std::vector<ProjectedImage>& images, const CalibratorOptions& options);

}  // namespace obscal::bench
