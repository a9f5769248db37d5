#include "calibrate_config.h"

#include <filesystem>
#include <utility>

#include "obscal/core/errors.h"
#include "obscal/cli/shared_options.h"
#include "obscal/cli/yaml_config.h"

namespace obscal::tools {
namespace {

// The engine's corner noise, TargetCamera::pixel_sigma_px: read from a TargetCamera (whose camera and
// target have no defaults of their own, so any valid ones stand in) rather than restated.
double defaultPixelNoisePx() {
  const TargetCamera engine{PinholeCamera(DistortionModel::kNone, {1.0, 1.0, 0.0, 0.0}, {}),
                            CalibrationTarget::checkerboard({2, 3, 1.0, 1.0})};
  return engine.pixel_sigma_px;
}

}  // namespace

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
  auto* camera = "Camera against a calibration target";
  app.add_option("--images", c.images,
                 "images of a calibration target: a ROS 1 bag (with --image-topic) or a folder in Kalibr's bagcreater "
                 "layout (cam0/<t_ns>.png, imu0.csv); calibrates the camera against the IMU (T_imu_cam)")
      ->group(camera);
  app.add_option("--image-topic", c.image_topic,
                 "the bag's sensor_msgs/Image or CompressedImage topic (a folder: the camera folder, default cam0)")
      ->group(camera);
  app.add_option("--target", c.target, "the target: Kalibr target.yaml (aprilgrid or checkerboard)")->group(camera);
  app.add_option("--camchain", c.camchain, "the camera's intrinsics and distortion: Kalibr camchain.yaml")->group(camera);
  app.add_option("--camera", c.camera,
                 "the camchain entry of the camera (default: a folder's camera folder, cam0 unless --image-topic "
                 "names another; for a bag cam0)")
      ->group(camera);
  app.add_option("--pixel-noise", c.pixel_noise_px, "corner noise per image axis, px (without it: estimated from the images, starting here)")
      ->check(cli::positiveNumber())
      ->default_str(cli::formatNumber(defaultPixelNoisePx()))
      ->group(camera);
  app.add_option("--detection-cache", c.detection_cache,
                 "file of the target detections, so that a rerun does not detect again (default: the result file's "
                 "path + .detections)")
      ->group(camera);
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
  app.add_option("--camchain-out", c.camchain_out,
                 "also write the result as a Kalibr camchain-imucam.yaml (T_cam_imu, timeshift_cam_imu, the "
                 "intrinsics as given; --images only)")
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

std::string outputPath(const CalibrateConfig& c) {
  if (!c.output.empty()) return c.output;
  return c.json ? "obscal_result.json" : "obscal_result.yaml";
}

std::string detectionCachePath(const CalibrateConfig& c) {
  return c.detection_cache.empty() ? outputPath(c) + ".detections" : c.detection_cache;
}

namespace {

// --images replaces the other inputs: the IMU is the body, the camera the sensor.
void validateTargetImages(const CalibrateConfig& c) {
  for (const auto& [name, value] : {std::pair<const char*, const std::string&>{"--local", c.local_file},
                                    {"--global", c.global_file},
                                    {"--global-position", c.global_position_file},
                                    {"--local-topic", c.local_topic},
                                    {"--global-topic", c.global_topic}}) {
    if (!value.empty()) {
      throw InvalidArgument(std::string("--images calibrates the camera against the IMU: give no ") + name);
    }
  }
  if (!c.bag.empty()) {
    throw InvalidArgument("--images takes the bag itself (--images run.bag --image-topic T --imu-topic T): give no --bag");
  }
  if (c.target.empty()) throw InvalidArgument("--images needs --target target.yaml (Kalibr's target file)");
  if (c.camchain.empty()) throw InvalidArgument("--images needs --camchain camchain.yaml (the camera's intrinsics)");
  if (!c.imu_file.empty() && !c.imu_topic.empty()) throw InvalidArgument("give --imu FILE or --imu-topic T, not both");
  std::error_code error;
  if (std::filesystem::is_directory(c.images, error)) {
    if (!c.imu_topic.empty()) {
      throw InvalidArgument("--imu-topic reads a bag, but --images '" + c.images +
                            "' is a folder: its imu0.csv is read, or give --imu FILE");
    }
  } else if (std::filesystem::exists(c.images, error)) {
    if (c.image_topic.empty()) throw InvalidArgument("--images '" + c.images + "' is a bag: give its --image-topic");
    if (c.imu_file.empty() && c.imu_topic.empty()) {
      throw InvalidArgument("--images '" + c.images + "' is a bag: give its --imu-topic (or --imu FILE)");
    }
  }  // a missing path: the image input names it
}

// The options that only mean something with --images.
void validateWithoutTargetImages(const CalibrateConfig& c) {
  for (const auto& [name, given] : {std::pair<const char*, bool>{"--image-topic", !c.image_topic.empty()},
                                    {"--target", !c.target.empty()},
                                    {"--camchain", !c.camchain.empty()},
                                    {"--camera", !c.camera.empty()},
                                    {"--pixel-noise", c.pixel_noise_px.has_value()},
                                    {"--detection-cache", !c.detection_cache.empty()},
                                    {"--camchain-out", !c.camchain_out.empty()}}) {
    if (given) throw InvalidArgument(std::string(name) + " needs --images (a camera against a calibration target)");
  }
}

}  // namespace

void validate(const CalibrateConfig& c) {
  if (targetImages(c)) {
    validateTargetImages(c);
  } else {
    validateWithoutTargetImages(c);
  }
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
  if (!c.imu_topic.empty() && !bag && !targetImages(c)) throw InvalidArgument("--imu-topic needs --bag");
  if (!c.imu_config.empty() && !imuBody(c)) throw InvalidArgument("--imu-config needs an IMU body stream (--imu or --imu-topic)");
  if (imuBody(c) && !c.report.empty()) {
    throw InvalidArgument("--report: the HTML report does not cover an IMU body stream yet (the result file does)");
  }
  if (bag) {
    if ((c.local_topic.empty() && c.imu_topic.empty()) || (c.global_topic.empty() && !sensorIsOdometry(c))) {
      throw InvalidArgument("--bag needs --local-topic (or --imu-topic) and --global-topic, or --imu-topic and --local-topic");
    }
  } else if (!targetImages(c)) {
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
  const std::string output = outputPath(c);
  const std::string cache = targetImages(c) ? detectionCachePath(c) : "";
  const std::vector<std::pair<const char*, const std::string*>> outputs = {
      {"-o/--output", &output}, {"--launch", &c.launch}, {"--camchain-out", &c.camchain_out}, {"--detection-cache", &cache}};
  for (const auto& [name, path] : outputs) {
    for (const std::string* input : {&c.local_file, &c.imu_file, &c.imu_config, &c.global_file, &c.global_position_file,
                                     &c.bag, &c.images, &c.target, &c.camchain}) {
      if (!path->empty() && !input->empty() && sameFile(*path, *input)) {
        throw InvalidArgument(std::string(name) + " '" + *path + "' is an input file; choose another output path");
      }
    }
  }
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (!outputs[i].second->empty() && !outputs[j].second->empty() && sameFile(*outputs[i].second, *outputs[j].second)) {
        throw InvalidArgument(std::string(outputs[i].first) + " '" + *outputs[i].second + "' is also " +
                              outputs[j].first + "; choose another path");
      }
    }
  }
}

}  // namespace obscal::tools
