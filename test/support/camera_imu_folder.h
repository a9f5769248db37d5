// A small simulated camera <-> IMU recording in Kalibr's bagcreater folder layout, for the tests of
// obscal_calibrate --images: the target rendered into every image at the camera's true pose
// (simulation/target_renderer.h), the IMU along the same motion (sensor_streams.h), and the Kalibr
// files a user would pass (target.yaml, camchain.yaml without T_cam_imu, imu.yaml).
//
// Contract
//   writeCameraImuFolder(directory, options) creates directory/ with
//     cam0/<t_ns>.png   the images, stamped in the camera's clock (t_imu = t_cam + tau_bc)
//     imu0.csv          EuRoC IMU CSV, 200 Hz, the noise of options.imu_noise
//     target.yaml       a 6 x 6 AprilGrid (target_views.h testAprilGrid)
//     camchain.yaml     cam0: EuRoC's cam0 at half resolution (376 x 240, radtan), rostopic /cam0/image_raw
//     imu.yaml          the IMU's noise densities (Kalibr's keys) and update_rate
//   and returns the paths and the truth. The target stands `target_distance_m` in front of the
//   camera's pose at the middle of the recording, facing it; the motion is the simulator's general
//   motion (rotation about every axis), small enough that the grid stays mostly in view.
//   Same options, same files bit for bit. Throws what the simulator and writers throw.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "obscal/core/se3.h"
#include "obscal/models/pinhole_camera.h"
#include "obscal/simulation/sensor_streams.h"

namespace obscal::test {

struct CameraImuFolderOptions {
  double duration_s = 20.0;
  double image_rate_hz = 10.0;
  int supersampling = 2;
  double noise_sigma_grey = 2.0;
  double target_distance_m = 0.8;
  // IMU b <- camera c, roughly EuRoC's cam0 (optical axis along the IMU's x), and t_b = t_c + tau_bc.
  SE3 T_bc = SE3(SO3::Exp(Eigen::Vector3d(1.2, -1.2, 1.2)), Eigen::Vector3d(-0.02, 0.065, 0.01));
  double tau_bc_s = 0.012;
  simulation::ImuNoise imu_noise{1.7e-4, 1.9e-5, 2.0e-3, 3.0e-3, Eigen::Vector3d(0.003, -0.002, 0.001),
                                 Eigen::Vector3d(0.05, -0.03, 0.08)};
  std::uint32_t seed = 3;
};

struct CameraImuFolder {
  std::string folder;  // the bagcreater folder (cam0/, imu0.csv)
  std::string target_yaml, camchain_yaml, imu_yaml;
  SE3 T_bc;  // the truth
  double tau_bc_s = 0.0;
  std::size_t images = 0;
  std::size_t images_with_corners = 0;  // images in which the renderer placed at least 16 corners
};

// The camera of the folder: EuRoC's cam0 at half resolution.
PinholeCamera halfResolutionEurocCamera();
constexpr int kHalfEurocWidth = 376;
constexpr int kHalfEurocHeight = 240;

CameraImuFolder writeCameraImuFolder(const std::string& directory, const CameraImuFolderOptions& options = {});

}  // namespace obscal::test
