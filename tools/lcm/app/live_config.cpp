#include "live_config.h"

#include <cmath>

#include "obscal/cli/imu_noise_file.h"
#include "obscal/cli/yaml_config.h"
#include "obscal/core/errors.h"

namespace obscal::tools {

void addOptions(CLI::App& app, LiveConfig& c) {
  auto* lcm = "LCM";
  app.add_option("--lcm-url", c.lcm_url,
                 "LCM provider URL (default: LCM's default, $LCM_DEFAULT_URL or udpm://239.255.76.67:7667?ttl=0); "
                 "a log file replays with file:///path/to/log?speed=0")->group(lcm);
  app.add_option("--local-channel", c.live.local_channel, "channel of the local odometry poses (pose_with_covariance_t)")
      ->capture_default_str()->group(lcm);
  app.add_option("--imu-channel", c.live.imu_channel, "channel of the IMU readings (imu_with_covariance_t), with --body-kind imu")
      ->capture_default_str()->group(lcm);
  app.add_option("--body-kind", c.body_kind, "the body stream: odometry (--local-channel) or imu (--imu-channel)")
      ->check(CLI::IsMember({"odometry", "imu"}))->capture_default_str()->group(lcm);
  app.add_option("--imu-config", c.imu_config,
                 "the IMU's noise densities: Kalibr imu.yaml (or imu chain) or EuRoC sensor.yaml, with --body-kind imu "
                 "(default: CalibratorOptions::imu_noise)")->group(lcm);
  app.add_option("--global-channel", c.live.global_channel, "channel of the global sensor poses (pose_with_covariance_t)")
      ->capture_default_str()->group(lcm);
  app.add_option("--global-position-channel", c.live.global_position_channel,
                 "channel of the global positions (position_with_covariance_t), with --global-kind position")
      ->capture_default_str()->group(lcm);
  app.add_option("--global-kind", c.global_kind,
                 "what the global channel carries: pose, position, or odometry (with --body-kind imu: a local "
                 "odometry's poses, of which only the increments are used)")
      ->check(CLI::IsMember({"pose", "position", "odometry"}))->capture_default_str()->group(lcm);
  app.add_option("--status-channel", c.live.status_channel, "channel of calibration_status_t; empty: publish none")
      ->capture_default_str()->group(lcm);
  app.add_option("--status-rate", c.live.status_rate_hz, "liveness: a status is also sent when none went out for 1/RATE seconds (every global message and every estimate publishes one)")
      ->check(CLI::PositiveNumber)->capture_default_str()->group(lcm);
  app.add_option("--estimate-rate", c.live.estimate_rate_hz, "calibrator estimates per second, at most")
      ->check(CLI::PositiveNumber)->capture_default_str()->group(lcm);
  app.add_option("--idle-timeout", c.idle_timeout_s,
                 "finish as on SIGINT once no message arrived for this many seconds (0: never; for log replay)")
      ->check(CLI::NonNegativeNumber)->capture_default_str()->group(lcm);

  cli::addCalibrationOptions(app, c.calibration);

  auto* outputs = "Outputs";
  app.add_option("--output,-o", c.output, "result file written on SIGINT/SIGTERM (default obscal_result.yaml, "
                                          "or .json with --json)")->group(outputs);
  app.add_flag("--json", c.json, "write the result as JSON instead of YAML")->group(outputs);
  app.add_option("--report", c.report, "also write the HTML report (FILE.html) at shutdown; docs/report.md")
      ->group(outputs);
  app.add_flag("--quiet,-q", c.quiet, "print only errors")->group(outputs);
  app.add_flag("--verbose,-v", c.verbose, "print every status as it is published")->group(outputs);
  cli::addConfigFileOption(app);
}

void validate(const LiveConfig& c) {
  cli::validate(c.calibration);
  if (c.quiet && c.verbose) throw InvalidArgument("--quiet and --verbose exclude each other");
  const std::string& global = c.global_kind == "position" ? c.live.global_position_channel : c.live.global_channel;
  const bool imu = c.body_kind == "imu";
  const std::string& body = imu ? c.live.imu_channel : c.live.local_channel;
  if (body.empty() || global.empty()) throw InvalidArgument("channel names must not be empty");
  if (body == global) throw InvalidArgument(std::string(imu ? "--imu-channel" : "--local-channel") + " and the global channel must differ");
  if (!c.imu_config.empty() && !imu) throw InvalidArgument("--imu-config needs --body-kind imu");
  if (c.global_kind == "odometry" && !imu) {
    throw InvalidArgument("--global-kind odometry needs --body-kind imu (an odometry against an odometry is not supported)");
  }
  if (c.live.status_channel == body || c.live.status_channel == global) {
    throw InvalidArgument("--status-channel must differ from the input channels");
  }
}

CalibratorOptions toCalibratorOptions(const LiveConfig& c) {
  CalibratorOptions o =
      cli::toCalibratorOptions(c.calibration, c.global_kind == "position" ? GlobalSensorKind::kPosition : GlobalSensorKind::kPose);
  if (c.body_kind == "imu") o.body_kind = BodySensorKind::kImu;
  if (c.global_kind == "odometry") o.pose_residuals = PoseResiduals::kIncrements;
  if (!c.imu_config.empty()) o.imu_noise = cli::readImuNoise(c.imu_config);
  return o;
}

}  // namespace obscal::tools
