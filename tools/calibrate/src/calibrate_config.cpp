#include "calibrate_config.h"

#include <filesystem>
#include <utility>

#include "obscal/core/errors.h"
#include "obscal/cli/yaml_config.h"

namespace obscal::tools {

void addOptions(CLI::App& app, CalibrateConfig& c) {
  auto* inputs = "Inputs";
  app.add_option("--local", c.local_file,
                 "local odometry poses: TUM, EuRoC CSV or hand-eye CSV (with --imu: the odometry calibrated against "
                 "the IMU, T_imu_odometry, from its increments)")
      ->group(inputs);
  app.add_option("--local-format", c.local_format, "format of --local: auto, tum, euroc, hand-eye")
      ->check(CLI::IsMember({"auto", "tum", "euroc", "hand-eye"}))->group(inputs);
  app.add_option("--global", c.global_file, "global sensor poses (T_world_sensor): TUM, EuRoC CSV or hand-eye CSV")
      ->group(inputs);
  app.add_option("--global-format", c.global_format, "format of --global: auto, tum, euroc, hand-eye")
      ->check(CLI::IsMember({"auto", "tum", "euroc", "hand-eye"}))->group(inputs);
  app.add_option("--global-position", c.global_position_file,
                 "global positions (GPS, total station): EuRoC-style 't[ns],x,y,z' or 't x y z' (seconds)")
      ->group(inputs);
  app.add_option("--imu", c.imu_file,
                 "IMU readings as the body stream: EuRoC IMU CSV 't[ns], w_xyz, a_xyz' (with --local: calibrated "
                 "against that odometry)")
      ->group(inputs);
  app.add_option("--imu-config", c.imu_config,
                 "the IMU's noise densities and rate: Kalibr imu.yaml (or imu chain) or EuRoC sensor.yaml "
                 "(default: CalibratorOptions::imu_noise)")
      ->group(inputs);
  app.add_option("--bag", c.bag, "ROS 1 bag holding --local-topic (or --imu-topic) and --global-topic")->group(inputs);
  app.add_option("--local-topic", c.local_topic,
                 "local pose topic (nav_msgs/Odometry, geometry_msgs/PoseStamped, PoseWithCovarianceStamped, "
                 "TransformStamped, tf2_msgs/TFMessage)")->group(inputs);
  app.add_option("--global-topic", c.global_topic,
                 "global topic: any pose type above, or sensor_msgs/NavSatFix / geometry_msgs/PointStamped")
      ->group(inputs);
  app.add_option("--imu-topic", c.imu_topic,
                 "sensor_msgs/Imu topic as the body stream (with --local-topic: calibrated against that odometry)")
      ->group(inputs);
  app.add_option("--local-parent-frame", c.local_parent_frame, "parent frame of a TFMessage local topic")->group(inputs);
  app.add_option("--local-child-frame", c.local_child_frame, "child frame of a TFMessage local topic")->group(inputs);
  app.add_option("--global-parent-frame", c.global_parent_frame, "parent frame of a TFMessage global topic")->group(inputs);
  app.add_option("--global-child-frame", c.global_child_frame, "child frame of a TFMessage global topic")->group(inputs);
  app.add_flag("--use-record-time", c.use_record_time, "stamp bag messages by record time instead of header stamps")
      ->group(inputs);
  app.add_flag("--skip-invalid", c.skip_invalid, "skip (and count) invalid lines or messages instead of stopping")
      ->group(inputs);

  cli::addCalibrationOptions(app, c.calibration);
  app.add_flag("--no-consistency-check", c.no_consistency_check,
               "skip calibrating each half of the recording to check that the data agree with themselves")
      ->group("Calibration");

  auto* outputs = "Outputs";
  app.add_option("--output,-o", c.output, "result file (default obscal_result.yaml, or .json with --json)")
      ->group(outputs);
  app.add_flag("--json", c.json, "write the result as JSON instead of YAML")->group(outputs);
  app.add_option("--launch", c.launch, "also write a ROS launch file with a static transform of the trusted result")
      ->group(outputs);
  app.add_option("--report", c.report, "also write the HTML report (FILE.html, self-contained; docs/report.md)")
      ->group(outputs);
  app.add_option("--body-frame", c.body_frame, "parent frame name in the launch file")->capture_default_str()->group(outputs);
  app.add_option("--sensor-frame", c.sensor_frame, "child frame name in the launch file")->capture_default_str()->group(outputs);
  app.add_flag("--quiet,-q", c.quiet, "print only errors")->group(outputs);
  app.add_flag("--verbose,-v", c.verbose, "print the calibrator's status and every read issue")->group(outputs);
  cli::addConfigFileOption(app);
}

namespace {

// True if both paths name the same existing file (or are the same path).
bool sameFile(const std::string& a, const std::string& b) {
  std::error_code error;
  if (std::filesystem::equivalent(a, b, error)) return true;
  return std::filesystem::weakly_canonical(a, error) == std::filesystem::weakly_canonical(b, error) && !error;
}

}  // namespace

void validate(const CalibrateConfig& c) {
  const bool files =
      !c.local_file.empty() || !c.imu_file.empty() || !c.global_file.empty() || !c.global_position_file.empty();
  const bool bag = !c.bag.empty();
  if (files && bag) throw InvalidArgument("give either --bag with topics or --local/--imu/--global files, not both");
  // With an IMU body, a local odometry is the sensor (IMU configuration F): then no global stream.
  if (!c.local_file.empty() && !c.imu_file.empty() && !(c.global_file.empty() && c.global_position_file.empty())) {
    throw InvalidArgument("--imu with --local calibrates the IMU against the odometry: give no --global or --global-position");
  }
  if (!c.local_topic.empty() && !c.imu_topic.empty() && !c.global_topic.empty()) {
    throw InvalidArgument("--imu-topic with --local-topic calibrates the IMU against the odometry: give no --global-topic");
  }
  if (!c.imu_topic.empty() && !bag) throw InvalidArgument("--imu-topic needs --bag");
  if (!c.imu_config.empty() && !imuBody(c)) throw InvalidArgument("--imu-config needs an IMU body stream (--imu or --imu-topic)");
  if (imuBody(c) && !c.report.empty()) {
    throw InvalidArgument("--report: the HTML report does not cover an IMU body stream yet (the result file does)");
  }
  if (bag) {
    if ((c.local_topic.empty() && c.imu_topic.empty()) || (c.global_topic.empty() && !sensorIsOdometry(c))) {
      throw InvalidArgument("--bag needs --local-topic (or --imu-topic) and --global-topic, or --imu-topic and --local-topic");
    }
  } else {
    if (c.local_file.empty() && c.imu_file.empty()) {
      throw InvalidArgument("missing input: give --local FILE or --imu FILE (or --bag FILE with topics)");
    }
    if (!sensorIsOdometry(c) && c.global_file.empty() == c.global_position_file.empty()) {
      throw InvalidArgument("give exactly one of --global FILE (poses) and --global-position FILE (positions)");
    }
  }
  cli::validate(c.calibration);
  if (c.quiet && c.verbose) throw InvalidArgument("--quiet and --verbose exclude each other");
  // An output that is one of the inputs would replace the data it was computed from.
  const std::string output = c.output.empty() ? (c.json ? "obscal_result.json" : "obscal_result.yaml") : c.output;
  for (const auto& [name, path] : {std::pair<const char*, const std::string&>{"-o/--output", output},
                                   std::pair<const char*, const std::string&>{"--launch", c.launch}}) {
    for (const std::string* input : {&c.local_file, &c.imu_file, &c.imu_config, &c.global_file, &c.global_position_file, &c.bag}) {
      if (!path.empty() && !input->empty() && sameFile(path, *input)) {
        throw InvalidArgument(std::string(name) + " '" + path + "' is an input file; choose another output path");
      }
    }
  }
  if (!c.launch.empty() && sameFile(c.launch, output)) {
    throw InvalidArgument("--launch '" + c.launch + "' is the result file; choose another path");
  }
}

}  // namespace obscal::tools
