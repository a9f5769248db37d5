// Command line of obscal_simulate: the options, and their translation into a Scenario.
//
// Contract: defineOptions binds every option to a SimulateArguments; toCommand converts the parsed
// text values (vectors, quaternions, geodetic origin) and throws obscal::InvalidArgument with a
// message that starts with the name of the option at fault.
#pragma once

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "obscal/simulation/camera_imu_files.h"
#include "obscal/simulation/camera_imu_scenario.h"
#include "obscal/simulation/scenario.h"

namespace obscal {
namespace simulation {

// Raw option values as parsed; vectors stay text ("x y z") until toCommand.
struct SimulateArguments {
  std::string motion = "general";
  double duration_s = 30.0;
  std::uint32_t seed = 1;
  double start_time_s = 1.7e9;
  std::string rotation_axis = "0 0 1";
  std::string translation_axis = "1 0 0";
  double angle_amplitude_rad = 0.5;
  double angular_rate_rad_s = 0.3;
  double translation_amplitude_m = 2.0;
  double speed_m_s = 1.0;
  double acceleration_m_s2 = 0.2;
  double local_rate_hz = 100.0;
  double global_rate_hz = 20.0;
  double gps_rate_hz = 10.0;
  double imu_rate_hz = 200.0;
  // 45 deg about z and a lever arm on every axis: a non-trivial default calibration.
  std::string extrinsic = "0.2 -0.1 0.3 0 0 0.38268343236508978 0.92387953251128674";
  bool extrinsic_given = false;  // --camera-imu: EuRoC cam0's T_imu_cam unless --extrinsic is given
  double time_offset_s = 0.015;
  std::string local_rotation_noise = "0.001";
  std::string local_position_noise = "0.001";
  std::string global_rotation_noise = "0.0005";
  std::string global_position_noise = "0.0005";
  std::string gps_noise = "0.02";
  // EuRoC's ADIS16448 (shared/data/euroc_mh01/imu0_sensor.yaml).
  double gyro_noise_density = 1.6968e-04;
  double gyro_random_walk = 1.9393e-05;
  double accel_noise_density = 2.0e-3;
  double accel_random_walk = 3.0e-3;
  std::string gyro_bias = "0 0 0";
  std::string accel_bias = "0 0 0";
  std::string gps_origin = "47.3763 8.5476 470";
  std::string output_directory = ".";
  bool tum = false;
  bool bag = false;
  bool truth = false;
  // Camera-IMU recordings (--camera-imu).
  bool camera_imu = false;
  std::string camera_motion = "target-wave";
  std::string target = "aprilgrid";
  std::string image_size = "752x480";
  int supersampling = 4;
  double image_rate_hz = 20.0;
  double image_noise_grey = 2.0;
  double exposure_s = 0.004;
  std::string folder;
  std::string camera_bag;
  std::string image_topic = "/cam0/image_raw";
  std::string imu_topic = "/imu0";
};

// What --camera-imu writes: the recording's options, and where.
struct CameraImuCommand {
  CameraImuOptions options;
  CameraImuTopics topics;
  std::string folder;      // empty: none
  std::string camera_bag;  // empty: none
};

struct SimulateCommand {
  Scenario scenario;
  std::string output_directory;
  bool write_tum = false;
  bool write_bag = false;
  bool write_truth = false;
  std::optional<CameraImuCommand> camera_imu;  // set with --camera-imu: then nothing else is written
};

void defineOptions(CLI::App& app, SimulateArguments& arguments);

// bag_available: whether this build can write bags (built with ROS). With none of --write-tum,
// --write-bag, --write-truth every available output is written.
SimulateCommand toCommand(const SimulateArguments& arguments, bool bag_available);

}  // namespace simulation
}  // namespace obscal
