// The parameters of obscal_ros_node, read from its private namespace (~) on the parameter server.
//
// Names are obscal_calibrate's long option names (docs/calibrate.md) with underscores instead of
// dashes (`--rotation-tolerance-deg` -> `~rotation_tolerance_deg`), and they map to the
// calibrator's options through the same function (tools/cli/src/calibration_settings.cpp), so a
// value means the same in the offline tool and the node. Node-only parameters: ~result_path, ~report_path,
// ~estimate_rate (Hz, obscal_lcm_live's --estimate-rate; ~estimate_period_s in s is its deprecated
// spelling), ~publish_tf. docs/ros.md lists them all.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <ros/node_handle.h>

#include "calibrate_config.h"
#include "obscal/calib/calibrator_options.h"

namespace obscal::ros_node {

struct NodeParameters {
  // The offline tool's configuration: topics (~local_topic or ~imu_topic for the body, with
  // ~imu_config its noise densities), TF frame pairs, use_record_time, every calibration option,
  // body_frame/sensor_frame (tf parent/child) and json. File inputs do not apply.
  tools::CalibrateConfig calibrate;
  std::string result_path;        // written atomically on shutdown; empty: obscal_result.yaml/.json
  std::string report_path;        // HTML report written atomically on shutdown (docs/report.md); empty: none
  double estimate_period_s = 2.0;  // wall-clock period of estimate() while data arrive (1 / ~estimate_rate)
  bool publish_tf = true;          // broadcast the trusted extrinsic on /tf_static

  // A camera against a calibration target, with ~imu_topic as the body (issue 14; as obscal_calibrate
  // --images): the camera is the sensor, its images' target corners its measurements.
  std::string image_topic;  // sensor_msgs/Image or sensor_msgs/CompressedImage
  std::string target;       // Kalibr target.yaml
  std::string camchain;     // Kalibr camchain.yaml with the camera's intrinsics and resolution
  std::string camera = "cam0";           // the camchain entry
  std::optional<double> pixel_noise_px;  // unset: estimated from the data (TargetCamera's value only starts)
  std::string camchain_out;              // Kalibr camchain-imucam.yaml of the final estimate; empty: none

  bool targetImages() const { return !image_topic.empty(); }
};

// Reads every parameter from `private_nh`; throws InvalidArgument naming the parameter when a
// value has the wrong type or is out of range, or when the topics name no configuration or two:
// ~local_topic or ~imu_topic with ~global_topic, or ~imu_topic with ~local_topic (the IMU against
// that odometry, tools::sensorIsOdometry), never all three; ~image_topic only with ~imu_topic (and then
// no ~local_topic or ~global_topic), with ~target and ~camchain; the camera's parameters only with
// ~image_topic. Unknown private parameters are returned in
// `unknown` (likely typos), so the caller can warn about them.
NodeParameters readParameters(const ros::NodeHandle& private_nh, std::vector<std::string>& unknown);

// The calibration parameters as --help lists them: `~name` (the shared option names of tools/cli
// with underscores), the default (the engine's) and the meaning.
std::string calibrationParameterHelp();

// The result file's path (result_path, or the offline tool's default name).
std::string resultPath(const NodeParameters& parameters);

}  // namespace obscal::ros_node
