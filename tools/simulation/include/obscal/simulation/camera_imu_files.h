// The text files a Kalibr user has beside a camera-IMU recording (camera_imu_scenario.h), as
// obscal_simulate writes them next to the images: the inputs of kalibr_calibrate_imu_camera
// without the answer, and the answer apart.
//
// Contract: pure functions of the recording's options, deterministic; every double the shortest
// text that reads back to the same value. The io readers (kalibr_camchain.h, kalibr_target_config.h,
// kalibr_imu_config.h) read them back to the same numbers; kalibr_imu_config.h refuses a zero
// density, so a noise-free recording's imu.yaml does not read back (as Kalibr would not use it).
//   camchain   Kalibr camchain.yaml: cam0 with the intrinsics, distortion, resolution and rostopic,
//              no T_cam_imu and no timeshift (what the calibration estimates).
//   target     Kalibr target.yaml of the rendered target.
//   imu        Kalibr imu.yaml: the four densities used, update_rate, rostopic.
//   truth      YAML: T_imu_cam (= T_bc, 4 rows of 4), T_cam_imu (its inverse), timeshift_cam_imu
//              (= tau_bc, s: t_imu = t_cam + shift), q_imu_cam_xyzw, r_imu_cam, the motion
//              (target-wave | target-wave-one-axis, its options, duration, start_time_ns), the
//              image options (rate_hz, width, height, noise_sigma_grey, exposure_s, blur_samples,
//              supersampling, frames), the IMU (rate_hz, densities, initial biases) and the seed.
#pragma once

#include <string>

#include "obscal/simulation/camera_imu_scenario.h"

namespace obscal {
namespace simulation {

struct CameraImuTopics {
  std::string image_topic = "/cam0/image_raw";
  std::string imu_topic = "/imu0";
};

struct CameraImuSideFiles {
  std::string camchain;
  std::string target;
  std::string imu;
  std::string truth;
};

CameraImuSideFiles cameraImuSideFiles(const CameraImuRecording& recording, const CameraImuTopics& topics = {});

}  // namespace simulation
}  // namespace obscal
