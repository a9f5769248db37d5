#include "calibrate_config.h"

#include <cmath>
#include <memory>

#include <filesystem>
#include <utility>

#include "obscal/core/errors.h"
#include "yaml_config.h"

namespace obscal::tools {

void addCalibrationOptions(CLI::App& app, CalibrationSettings& c) {
  auto* calib = "Calibration";
  app.add_option("--initial-extrinsic", c.initial_extrinsic,
                 "prior T_body_sensor as 'x y z qx qy qz qw' (default identity); unobservable directions stay here")
      ->expected(7)->group(calib);
  app.add_option("--initial-time-offset", c.initial_time_offset_s, "prior time offset in s (t_body = t_sensor + offset)")
      ->group(calib);
  app.add_option("--time-offset-search", c.time_offset_search, "time-offset search range 'min max' in s")
      ->expected(2)->capture_default_str()->group(calib);
  app.add_flag("--wide-time-offset-search", c.wide_time_offset_search,
               "search time offsets in [-600, 600] s (clocks minutes apart)")->group(calib);
  app.add_flag("--no-initialisation", c.no_initialisation,
               "start from the prior instead of cross-correlation, hand-eye and least squares")->group(calib);
  // The noise levels are estimated from the data unless one of them is given; then all four are
  // fixed (the ones not given at the engine's defaults).
  app.add_option("--local-rotation-noise", c.local_rotation_noise,
                 "odometry rotation noise (random walk, also the slow drift between the streams), rad/sqrt(s); "
                 "default: estimated from the data")
      ->check(CLI::PositiveNumber)->group(calib);
  app.add_option("--local-translation-noise", c.local_translation_noise,
                 "odometry translation noise (random walk), m/sqrt(s); default: estimated from the data")
      ->check(CLI::PositiveNumber)->group(calib);
  app.add_option("--global-rotation-noise", c.global_rotation_noise,
                 "global rotation noise in rad (when a message has no usable covariance); default: estimated")
      ->check(CLI::PositiveNumber)->group(calib);
  app.add_option("--global-translation-noise", c.global_translation_noise,
                 "global position noise in m (when a message has no usable covariance); default: estimated")
      ->check(CLI::PositiveNumber)->group(calib);
  app.add_option("--rotation-tolerance-deg", c.rotation_tolerance_deg, "trust tolerance of the extrinsic rotation")
      ->check(CLI::PositiveNumber)->capture_default_str()->group(calib);
  app.add_option("--translation-tolerance-m", c.translation_tolerance_m, "trust tolerance of the extrinsic translation")
      ->check(CLI::PositiveNumber)->capture_default_str()->group(calib);
  app.add_option("--time-offset-tolerance-s", c.time_offset_tolerance_s, "trust tolerance of the time offset")
      ->check(CLI::PositiveNumber)->capture_default_str()->group(calib);
  app.add_option("--window", c.window, "sliding-window length in keyframes")
      ->check(CLI::Range(4, 100000))->capture_default_str()->group(calib);
}

void addOptions(CLI::App& app, CalibrateConfig& c) {
  auto formatter = std::make_shared<YamlConfig>();
  app.config_formatter(formatter);
  app.set_config("--config", "", "YAML file of options (keys: the long option names)");

  auto* inputs = "Inputs";
  app.add_option("--local", c.local_file, "local odometry poses: TUM, EuRoC CSV or hand-eye CSV")->group(inputs);
  app.add_option("--local-format", c.local_format, "format of --local: auto, tum, euroc, hand-eye")
      ->check(CLI::IsMember({"auto", "tum", "euroc", "hand-eye"}))->group(inputs);
  app.add_option("--global", c.global_file, "global sensor poses (T_world_sensor): TUM, EuRoC CSV or hand-eye CSV")
      ->group(inputs);
  app.add_option("--global-format", c.global_format, "format of --global: auto, tum, euroc, hand-eye")
      ->check(CLI::IsMember({"auto", "tum", "euroc", "hand-eye"}))->group(inputs);
  app.add_option("--global-position", c.global_position_file,
                 "global positions (GPS, total station): EuRoC-style 't[ns],x,y,z' or 't x y z' (seconds)")
      ->group(inputs);
  app.add_option("--bag", c.bag, "ROS 1 bag holding --local-topic and --global-topic")->group(inputs);
  app.add_option("--local-topic", c.local_topic,
                 "local pose topic (nav_msgs/Odometry, geometry_msgs/PoseStamped, PoseWithCovarianceStamped, "
                 "TransformStamped, tf2_msgs/TFMessage)")->group(inputs);
  app.add_option("--global-topic", c.global_topic,
                 "global topic: any pose type above, or sensor_msgs/NavSatFix / geometry_msgs/PointStamped")
      ->group(inputs);
  app.add_option("--local-parent-frame", c.local_parent_frame, "parent frame of a TFMessage local topic")->group(inputs);
  app.add_option("--local-child-frame", c.local_child_frame, "child frame of a TFMessage local topic")->group(inputs);
  app.add_option("--global-parent-frame", c.global_parent_frame, "parent frame of a TFMessage global topic")->group(inputs);
  app.add_option("--global-child-frame", c.global_child_frame, "child frame of a TFMessage global topic")->group(inputs);
  app.add_flag("--use-record-time", c.use_record_time, "stamp bag messages by record time instead of header stamps")
      ->group(inputs);
  app.add_flag("--skip-invalid", c.skip_invalid, "skip (and count) invalid lines or messages instead of stopping")
      ->group(inputs);

  addCalibrationOptions(app, c.calibration);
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
  // A key of the config file that is no option is refused, naming the nearest option.
  std::vector<std::string> keys;
  for (const CLI::Option* option : app.get_options()) {
    if (!option->get_lnames().empty()) keys.push_back(option->get_lnames().front());
  }
  formatter->setValidKeys(keys);
}

namespace {

constexpr double kMaxTimeOffsetS = 86400.0;

// True if both paths name the same existing file (or are the same path).
bool sameFile(const std::string& a, const std::string& b) {
  std::error_code error;
  if (std::filesystem::equivalent(a, b, error)) return true;
  return std::filesystem::weakly_canonical(a, error) == std::filesystem::weakly_canonical(b, error) && !error;
}

}  // namespace

void validate(const CalibrateConfig& c) {
  const bool files = !c.local_file.empty() || !c.global_file.empty() || !c.global_position_file.empty();
  const bool bag = !c.bag.empty();
  if (files && bag) throw InvalidArgument("give either --bag with topics or --local/--global files, not both");
  if (bag) {
    if (c.local_topic.empty() || c.global_topic.empty()) {
      throw InvalidArgument("--bag needs --local-topic and --global-topic");
    }
  } else {
    if (c.local_file.empty()) throw InvalidArgument("missing input: give --local FILE (or --bag FILE with topics)");
    if (c.global_file.empty() == c.global_position_file.empty()) {
      throw InvalidArgument("give exactly one of --global FILE (poses) and --global-position FILE (positions)");
    }
  }
  validate(c.calibration);
  if (c.quiet && c.verbose) throw InvalidArgument("--quiet and --verbose exclude each other");
  // An output that is one of the inputs would replace the data it was computed from.
  const std::string output = c.output.empty() ? (c.json ? "obscal_result.json" : "obscal_result.yaml") : c.output;
  for (const auto& [name, path] : {std::pair<const char*, const std::string&>{"-o/--output", output},
                                   std::pair<const char*, const std::string&>{"--launch", c.launch}}) {
    for (const std::string* input : {&c.local_file, &c.global_file, &c.global_position_file, &c.bag}) {
      if (!path.empty() && !input->empty() && sameFile(path, *input)) {
        throw InvalidArgument(std::string(name) + " '" + path + "' is an input file; choose another output path");
      }
    }
  }
  if (!c.launch.empty() && sameFile(c.launch, output)) {
    throw InvalidArgument("--launch '" + c.launch + "' is the result file; choose another path");
  }
}

void validate(const CalibrationSettings& c) {
  if (c.time_offset_search.size() != 2 || !(c.time_offset_search[0] < c.time_offset_search[1])) {
    throw InvalidArgument("--time-offset-search needs 'min max' with min < max");
  }
  for (const double bound : c.time_offset_search) {
    if (!(std::abs(bound) <= kMaxTimeOffsetS)) {
      throw InvalidArgument("--time-offset-search: " + std::to_string(bound) + " s is beyond +-" +
                            std::to_string(static_cast<int>(kMaxTimeOffsetS)) + " s (a day)");
    }
  }
  if (c.initial_time_offset_s && !(std::abs(*c.initial_time_offset_s) <= kMaxTimeOffsetS)) {
    throw InvalidArgument("--initial-time-offset must be a finite number of seconds within +-" +
                          std::to_string(static_cast<int>(kMaxTimeOffsetS)));
  }
  for (const double v : c.initial_extrinsic) {
    if (!(std::abs(v) <= 1e6)) throw InvalidArgument("--initial-extrinsic: every number must be finite and within +-1e6");
  }
  // Unset noise levels are estimated from the data; a given one must be sane.
  for (const auto& [name, v] : {std::pair<const char*, double>{"--local-rotation-noise", c.local_rotation_noise.value_or(1.0)},
                                {"--local-translation-noise", c.local_translation_noise.value_or(1.0)},
                                {"--global-rotation-noise", c.global_rotation_noise.value_or(1.0)},
                                {"--global-translation-noise", c.global_translation_noise.value_or(1.0)},
                                {"--rotation-tolerance-deg", c.rotation_tolerance_deg},
                                {"--translation-tolerance-m", c.translation_tolerance_m},
                                {"--time-offset-tolerance-s", c.time_offset_tolerance_s}}) {
    if (!(v > 0.0 && v < 1e6)) throw InvalidArgument(std::string(name) + " must be positive and finite");
  }
  if (!c.initial_extrinsic.empty() && c.initial_extrinsic.size() != 7) {
    throw InvalidArgument("--initial-extrinsic needs 7 numbers: x y z qx qy qz qw");
  }
  // The estimate never leaves the search range, so the prior must lie in it.
  const double lo = c.wide_time_offset_search ? -600.0 : c.time_offset_search[0];
  const double hi = c.wide_time_offset_search ? 600.0 : c.time_offset_search[1];
  if (c.initial_time_offset_s && !(*c.initial_time_offset_s >= lo && *c.initial_time_offset_s <= hi)) {
    throw InvalidArgument("--initial-time-offset " + std::to_string(*c.initial_time_offset_s) +
                          " s lies outside the time-offset search range [" + std::to_string(lo) + ", " +
                          std::to_string(hi) + "] s: give a --time-offset-search range that contains it");
  }
}

CalibratorOptions toCalibratorOptions(const CalibrationSettings& c, bool position_sensor) {
  CalibratorOptions o;
  o.global_kind = position_sensor ? GlobalSensorKind::kPosition : GlobalSensorKind::kPose;
  if (!c.initial_extrinsic.empty()) {
    const auto& e = c.initial_extrinsic;
    const Eigen::Quaterniond q(e[6], e[3], e[4], e[5]);
    try {
      o.prior_T_bc = SE3(SO3::fromQuaternion(q, 1e-3), Eigen::Vector3d(e[0], e[1], e[2]));
    } catch (const InvalidArgument& error) {
      throw InvalidArgument(std::string("--initial-extrinsic: ") + error.what());
    }
  }
  o.time_offset_search_min_s = c.wide_time_offset_search ? -600.0 : c.time_offset_search[0];
  o.time_offset_search_max_s = c.wide_time_offset_search ? 600.0 : c.time_offset_search[1];
  const bool zero_in_range = o.time_offset_search_min_s <= 0.0 && 0.0 <= o.time_offset_search_max_s;
  o.prior_tau_bc_s = c.initial_time_offset_s.value_or(
      zero_in_range ? 0.0 : 0.5 * (o.time_offset_search_min_s + o.time_offset_search_max_s));
  o.initialise_from_data = !c.no_initialisation;
  o.estimate_noise_from_data = !c.local_rotation_noise && !c.local_translation_noise && !c.global_rotation_noise &&
                               !c.global_translation_noise;
  o.local_rotation_noise_rad_per_sqrt_s = c.local_rotation_noise.value_or(o.local_rotation_noise_rad_per_sqrt_s);
  o.local_translation_noise_m_per_sqrt_s = c.local_translation_noise.value_or(o.local_translation_noise_m_per_sqrt_s);
  o.global_rotation_noise_rad = c.global_rotation_noise.value_or(o.global_rotation_noise_rad);
  o.global_translation_noise_m = c.global_translation_noise.value_or(o.global_translation_noise_m);
  o.tolerances.rotation_rad = c.rotation_tolerance_deg * M_PI / 180.0;
  o.tolerances.translation_m = c.translation_tolerance_m;
  o.tolerances.time_s = c.time_offset_tolerance_s;
  o.window_keyframes = static_cast<std::size_t>(c.window);
  return o;
}

}  // namespace obscal::tools
