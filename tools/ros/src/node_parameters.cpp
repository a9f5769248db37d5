#include "node_parameters.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <ros/console.h>

#include "obscal/cli/calibration_settings.h"
#include "obscal/cli/shared_options.h"
#include "obscal/core/errors.h"

namespace obscal::ros_node {
namespace {

// Reads ~name into value if present; a present value of the wrong type is an error, not a default.
template <typename T>
void read(const ros::NodeHandle& nh, const std::string& name, T& value, std::vector<std::string>& known) {
  known.push_back(name);
  if (!nh.hasParam(name)) return;
  if (!nh.getParam(name, value)) {
    throw InvalidArgument("parameter ~" + name + " has the wrong type (see docs/ros.md)");
  }
}

void readPositive(const ros::NodeHandle& nh, const std::string& name, double& value, std::vector<std::string>& known) {
  read(nh, name, value, known);
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw InvalidArgument("parameter ~" + name + " must be a number > 0, got " + std::to_string(value));
  }
}

// A noise level: absent, the calibrator estimates it from the data; present, it fixes every level.
void readNoise(const ros::NodeHandle& nh, const std::string& name, double& value, bool& given,
               std::vector<std::string>& known) {
  if (nh.hasParam(name)) given = true;
  readPositive(nh, name, value, known);
}

// A tolerance in degrees into the engine's radians.
void readDegrees(const ros::NodeHandle& nh, const std::string& name, double& value_rad, std::vector<std::string>& known) {
  double degrees = value_rad / cli::kRadiansPerDegree;
  readPositive(nh, name, degrees, known);
  if (nh.hasParam(name)) value_rad = degrees * cli::kPi / 180.0;
}

// The camera against a target: ~image_topic and what it needs.
void readCameraParameters(const ros::NodeHandle& nh, NodeParameters& p, std::vector<std::string>& known) {
  read(nh, "image_topic", p.image_topic, known);
  read(nh, "target", p.target, known);
  read(nh, "camchain", p.camchain, known);
  read(nh, "camera", p.camera, known);
  read(nh, "camchain_out", p.camchain_out, known);
  if (nh.hasParam("pixel_noise")) {
    double sigma = 0.0;
    readPositive(nh, "pixel_noise", sigma, known);
    p.pixel_noise_px = sigma;
  } else {
    known.push_back("pixel_noise");
  }
}

void checkCameraConfiguration(const NodeParameters& p) {
  const tools::CalibrateConfig& c = p.calibrate;
  if (!c.global_topic.empty() || !c.local_topic.empty()) {
    throw InvalidArgument(std::string("parameter ~image_topic makes the camera the sensor: give no ") +
                          (c.global_topic.empty() ? "~local_topic" : "~global_topic") +
                          " (the camera is calibrated against ~imu_topic)");
  }
  if (c.imu_topic.empty()) throw InvalidArgument("parameter ~image_topic needs ~imu_topic (the camera is calibrated against an IMU)");
  if (p.target.empty()) throw InvalidArgument("parameter ~image_topic needs ~target (Kalibr target.yaml)");
  if (p.camchain.empty()) throw InvalidArgument("parameter ~image_topic needs ~camchain (Kalibr camchain.yaml with the intrinsics)");
  if (p.camera.empty()) throw InvalidArgument("parameter ~camera must name a camchain entry (cam0, cam1, ...)");
}

}  // namespace

NodeParameters readParameters(const ros::NodeHandle& nh, std::vector<std::string>& unknown) {
  NodeParameters p;
  tools::CalibrateConfig& c = p.calibrate;
  std::vector<std::string> known;
  read(nh, "local_topic", c.local_topic, known);
  read(nh, "imu_topic", c.imu_topic, known);
  read(nh, "imu_config", c.imu_config, known);
  read(nh, "global_topic", c.global_topic, known);
  read(nh, "local_parent_frame", c.local_parent_frame, known);
  read(nh, "local_child_frame", c.local_child_frame, known);
  read(nh, "global_parent_frame", c.global_parent_frame, known);
  read(nh, "global_child_frame", c.global_child_frame, known);
  read(nh, "use_record_time", c.use_record_time, known);

  read(nh, "initial_extrinsic", c.calibration.initial_extrinsic, known);
  if (nh.hasParam("initial_time_offset")) {
    double offset = 0.0;
    read(nh, "initial_time_offset", offset, known);
    c.calibration.initial_time_offset_s = offset;
  } else {
    known.push_back("initial_time_offset");
  }
  read(nh, "time_offset_search", c.calibration.time_offset_search, known);
  read(nh, "wide_time_offset_search", c.calibration.wide_time_offset_search, known);
  read(nh, "no_initialisation", c.calibration.no_initialisation, known);
  bool& noise_given = c.calibration.noise_given;
  readNoise(nh, "local_rotation_noise", c.calibration.local_rotation_noise, noise_given, known);
  readNoise(nh, "local_translation_noise", c.calibration.local_translation_noise, noise_given, known);
  readNoise(nh, "global_rotation_noise", c.calibration.global_rotation_noise, noise_given, known);
  readNoise(nh, "global_translation_noise", c.calibration.global_translation_noise, noise_given, known);
  readDegrees(nh, "rotation_tolerance_deg", c.calibration.tolerances.rotation_rad, known);
  readPositive(nh, "translation_tolerance_m", c.calibration.tolerances.translation_m, known);
  readPositive(nh, "time_offset_tolerance_s", c.calibration.tolerances.time_s, known);
  read(nh, "window", c.calibration.window, known);
  read(nh, "max_iterations", c.calibration.max_iterations, known);
  read(nh, "metric_odometry", c.calibration.metric_odometry, known);

  read(nh, "json", c.json, known);
  read(nh, "body_frame", c.body_frame, known);
  read(nh, "sensor_frame", c.sensor_frame, known);
  read(nh, "result_path", p.result_path, known);
  read(nh, "report_path", p.report_path, known);
  // ~estimate_rate in Hz, as obscal_lcm_live's --estimate-rate; ~estimate_period_s (s) is its old spelling.
  double estimate_rate_hz = 1.0 / p.estimate_period_s;
  readPositive(nh, "estimate_rate", estimate_rate_hz, known);
  if (nh.hasParam("estimate_period_s")) {
    ROS_WARN("obscal_ros_node: note: ~estimate_period_s is deprecated; use ~estimate_rate (in Hz)");
    double period_s = 0.0;
    readPositive(nh, "estimate_period_s", period_s, known);
    estimate_rate_hz = 1.0 / period_s;
  } else {
    known.push_back("estimate_period_s");
  }
  p.estimate_period_s = 1.0 / estimate_rate_hz;
  read(nh, "publish_tf", p.publish_tf, known);
  readCameraParameters(nh, p, known);

  // Four configurations: ~local_topic + ~global_topic (odometry body), ~imu_topic + ~global_topic
  // (IMU body), ~imu_topic + ~local_topic (IMU body, the odometry as the sensor: configuration F),
  // ~imu_topic + ~image_topic (IMU body, a camera seeing a target).
  const int topics = !c.local_topic.empty() + !c.imu_topic.empty() + !c.global_topic.empty();
  if (p.targetImages()) {
    checkCameraConfiguration(p);
  } else if (topics == 3) {
    throw InvalidArgument("parameters ~imu_topic with ~local_topic calibrate the IMU against that odometry: give no "
                          "~global_topic (or leave ~local_topic empty to calibrate the IMU against ~global_topic)");
  }
  if (!p.targetImages() && topics < 2) {
    throw InvalidArgument("parameters: give ~local_topic (odometry) or ~imu_topic (IMU) with ~global_topic, or "
                          "~imu_topic with ~local_topic (the IMU against that odometry) or ~image_topic (a camera)");
  }
  if (tools::sensorIsOdometry(c) && !(c.global_parent_frame.empty() && c.global_child_frame.empty())) {
    throw InvalidArgument("parameters ~global_parent_frame/~global_child_frame need ~global_topic; with ~imu_topic and "
                          "~local_topic the odometry's TFMessage frames are ~local_parent_frame/~local_child_frame");
  }
  if (!p.targetImages()) {
    for (const auto& [name, given] : {std::pair<const char*, bool>{"~target", !p.target.empty()},
                                      {"~camchain", !p.camchain.empty()},
                                      {"~camchain_out", !p.camchain_out.empty()},
                                      {"~pixel_noise", p.pixel_noise_px.has_value()},
                                      {"~camera", p.camera != "cam0"}}) {
      if (given) throw InvalidArgument(std::string("parameter ") + name + " needs ~image_topic (a camera against a target)");
    }
  }
  if (!c.imu_config.empty() && c.imu_topic.empty()) throw InvalidArgument("parameter ~imu_config needs ~imu_topic");
  if (c.calibration.time_offset_search.size() != 2 || !(c.calibration.time_offset_search[0] < c.calibration.time_offset_search[1])) {
    throw InvalidArgument("parameter ~time_offset_search needs [min, max] with min < max");
  }
  if (!c.calibration.initial_extrinsic.empty() && c.calibration.initial_extrinsic.size() != 7) {
    throw InvalidArgument("parameter ~initial_extrinsic needs [x, y, z, qx, qy, qz, qw]");
  }
  if (c.calibration.window < 4) throw InvalidArgument("parameter ~window must be >= 4");
  if (c.calibration.max_iterations < 1) throw InvalidArgument("parameter ~max_iterations must be >= 1");
  if (c.body_frame.empty() || c.sensor_frame.empty() || c.body_frame == c.sensor_frame) {
    throw InvalidArgument("parameters ~body_frame and ~sensor_frame must be two different, non-empty frame names");
  }

  std::vector<std::string> names;
  nh.getParamNames(names);
  const std::string prefix = nh.getNamespace() + "/";
  for (const std::string& name : names) {
    if (name.rfind(prefix, 0) != 0) continue;
    const std::string key = name.substr(prefix.size());
    if (std::find(known.begin(), known.end(), key) == known.end()) unknown.push_back(key);
  }
  return p;
}

std::string calibrationParameterHelp() {
  CLI::App app;
  cli::CalibrationSettings defaults;
  cli::addCalibrationOptions(app, defaults);
  std::string help;
  for (const CLI::Option* option : app.get_options()) {
    if (option->get_group() != "Calibration") continue;
    std::string name = option->get_lnames().front();
    std::replace(name.begin(), name.end(), '-', '_');
    help += "  ~" + name + (option->get_default_str().empty() ? "" : " = " + option->get_default_str()) + "\n      " +
            option->get_description() + "\n";
  }
  return help;
}

std::string resultPath(const NodeParameters& p) {
  if (!p.result_path.empty()) return p.result_path;
  return p.calibrate.json ? "obscal_result.json" : "obscal_result.yaml";
}

}  // namespace obscal::ros_node
