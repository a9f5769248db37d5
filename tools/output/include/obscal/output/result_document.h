// The calibration result as one document, rendered as YAML (default) or JSON; shared by
// obscal_calibrate, obscal_lcm_live and obscal_ros_node so that every tool writes the same schema.
//
// Keys (docs/calibrate.md): T_body_sensor (4x4, Kalibr style, body <- sensor), its quaternion
// (x y z w) and translation, timeshift_sensor_body (t_body = t_sensor + shift, Kalibr's
// timeshift_cam_imu convention), the covariance with its axis order, per parameter block its
// trusted flag, verdict, standard deviations, unobservable directions, reason and advice, and the
// calibrator's counts. Each tool adds an "input" section of its own. Infinite standard deviations
// are written as .inf in YAML and null in JSON.
// What the sensor's poses were used as is not in the estimate but in the options the tool built the
// calibrator with: with PoseResiduals::kIncrements (an IMU against a local odometry, configuration F)
// `sensor` is "local_odometry", and `sensor_poses` and `world` say that only the odometry's
// increments entered and that no world frame is part of the result. Every other configuration's
// document is the same with or without the options.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "obscal/calib/calibration_result.h"
#include "obscal/calib/calibrator_options.h"

namespace obscal::output {

using Document = nlohmann::ordered_json;

Document calibrationDocument(const CalibrationEstimate& estimate, const CalibratorOptions& options);
std::string renderYaml(const Document& document);
std::string renderJson(const Document& document);

// A ROS launch file publishing the extrinsic with tf2_ros' static_transform_publisher when both
// extrinsic blocks are trusted; otherwise a launch file that publishes nothing and says why, so
// an untrusted value is never published as if it were known.
std::string renderLaunch(const CalibrationEstimate& estimate, const std::string& body_frame,
                         const std::string& sensor_frame);

}  // namespace obscal::output
