// The configuration of obscal_calibrate: every command-line option (and YAML config key, same
// names). The calibration options (cli::CalibrationSettings, tools/cli) are shared with
// obscal_lcm_live and obscal_ros_node, so that every tool reads the same names with the same meaning.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "obscal/cli/calibration_settings.h"

namespace obscal::tools {

struct CalibrateConfig {
  // Inputs: files...
  std::string local_file, local_format = "auto";
  std::string global_file, global_format = "auto";
  std::string global_position_file;
  std::string imu_file;  // an IMU as the body stream instead of --local (EuRoC IMU CSV)
  // ...or a bag.
  std::string bag;
  std::string local_topic, global_topic;
  std::string imu_topic;  // sensor_msgs/Imu as the body stream instead of --local-topic
  std::string imu_config;  // the IMU's noise densities: Kalibr imu.yaml or EuRoC sensor.yaml
  // ...or images of a calibration target: a camera calibrated against the IMU (the body), from a bag
  // or a folder in Kalibr's bagcreater layout (cam0/<t_ns>.png, imu0.csv).
  std::string images;       // the bag or the folder
  std::string image_topic;  // the bag's image topic (a folder: the camera folder, default cam0)
  std::string target;       // Kalibr target.yaml
  std::string camchain;     // Kalibr camchain.yaml holding the camera's intrinsics
  std::string camera;       // the camchain entry; empty: a folder's camera folder, for a bag cam0
  std::optional<double> pixel_noise_px;  // unset: TargetCamera::pixel_sigma_px (calibrator_options.h)
  std::string detection_cache;  // empty: beside the result file (detectionCachePath)
  std::string local_parent_frame, local_child_frame, global_parent_frame, global_child_frame;
  bool use_record_time = false;
  bool skip_invalid = false;

  cli::CalibrationSettings calibration;
  bool no_consistency_check = false;  // skip the split-half check (consistency_check.h)

  // Outputs.
  std::string output;  // default obscal_result.yaml, or .json with --json
  bool json = false;
  std::string launch;
  std::string report;  // HTML report (docs/report.md), or empty
  std::string camchain_out;  // Kalibr camchain-imucam.yaml of the result (--images only)
  std::string body_frame = "body", sensor_frame = "sensor";
  bool quiet = false, verbose = false;
};

// The ROS node builds the calibrator's options from a CalibrateConfig as this tool does.
using cli::toCalibratorOptions;

// A camera against a calibration target (--images): the IMU is the body, the camera the sensor.
inline bool targetImages(const CalibrateConfig& config) { return !config.images.empty(); }
// Whether the body stream is an IMU (--imu or --imu-topic, or --images' IMU) rather than odometry poses.
inline bool imuBody(const CalibrateConfig& config) {
  return !config.imu_file.empty() || !config.imu_topic.empty() || targetImages(config);
}
// An IMU body with a local odometry (--local or --local-topic): the odometry is the sensor, and only
// its increments enter (CalibratorOptions::PoseResiduals::kIncrements, IMU configuration F).
inline bool sensorIsOdometry(const CalibrateConfig& config) {
  return imuBody(config) && (!config.local_file.empty() || !config.local_topic.empty());
}

// The result file: -o, or obscal_result.yaml (.json with --json).
std::string outputPath(const CalibrateConfig& config);
// The detection cache of --images: --detection-cache, or the result file's path + ".detections".
std::string detectionCachePath(const CalibrateConfig& config);

// Registers every option of obscal_calibrate on `app` (with the YAML config-file reader).
void addOptions(CLI::App& app, CalibrateConfig& config);
// Checks combinations CLI11 cannot express; throws InvalidArgument naming the options at fault:
// also an output (-o, --launch) that is one of the input files, and non-finite or absurd numbers
// (time offsets beyond a day, noise or tolerances not positive and finite).
void validate(const CalibrateConfig& config);

}  // namespace obscal::tools
