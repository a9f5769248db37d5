#include "live_config.h"

#include <cmath>

#include "obscal/core/errors.h"

namespace obscal::tools {

void addOptions(CLI::App& app, LiveConfig& c) {
  auto* lcm = "LCM";
  app.add_option("--lcm-url", c.lcm_url,
                 "LCM provider URL (default: LCM's default, $LCM_DEFAULT_URL or udpm://239.255.76.67:7667?ttl=0); "
                 "a log file replays with file:///path/to/log?speed=0")->group(lcm);
  app.add_option("--local-channel", c.live.local_channel, "channel of the local odometry poses (pose_with_covariance_t)")
      ->capture_default_str()->group(lcm);
  app.add_option("--global-channel", c.live.global_channel, "channel of the global sensor poses (pose_with_covariance_t)")
      ->capture_default_str()->group(lcm);
  app.add_option("--global-position-channel", c.live.global_position_channel,
                 "channel of the global positions (position_with_covariance_t), with --global-kind position")
      ->capture_default_str()->group(lcm);
  app.add_option("--global-kind", c.global_kind, "what the global sensor measures: pose or position")
      ->check(CLI::IsMember({"pose", "position"}))->capture_default_str()->group(lcm);
  app.add_option("--status-channel", c.live.status_channel, "channel of calibration_status_t; empty: publish none")
      ->capture_default_str()->group(lcm);
  app.add_option("--status-rate", c.live.status_rate_hz, "status messages per second (also sent when trust changes)")
      ->check(CLI::PositiveNumber)->capture_default_str()->group(lcm);
  app.add_option("--estimate-rate", c.live.estimate_rate_hz, "calibrator estimates per second, at most")
      ->check(CLI::PositiveNumber)->capture_default_str()->group(lcm);
  app.add_option("--idle-timeout", c.idle_timeout_s,
                 "finish as on SIGINT once no message arrived for this many seconds (0: never; for log replay)")
      ->check(CLI::NonNegativeNumber)->capture_default_str()->group(lcm);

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
  app.add_option("--local-rotation-noise", c.local_rotation_noise, "odometry rotation noise, rad/sqrt(s)")
      ->check(CLI::PositiveNumber)->capture_default_str()->group(calib);
  app.add_option("--local-translation-noise", c.local_translation_noise, "odometry translation noise, m/sqrt(s)")
      ->check(CLI::PositiveNumber)->capture_default_str()->group(calib);
  app.add_option("--global-rotation-noise", c.global_rotation_noise,
                 "global rotation noise in rad (used when a message has no covariance)")
      ->check(CLI::PositiveNumber)->capture_default_str()->group(calib);
  app.add_option("--global-translation-noise", c.global_translation_noise,
                 "global position noise in m (used when a message has no covariance)")
      ->check(CLI::PositiveNumber)->capture_default_str()->group(calib);
  app.add_option("--rotation-tolerance-deg", c.rotation_tolerance_deg, "trust tolerance of the extrinsic rotation")
      ->check(CLI::PositiveNumber)->capture_default_str()->group(calib);
  app.add_option("--translation-tolerance-m", c.translation_tolerance_m, "trust tolerance of the extrinsic translation")
      ->check(CLI::PositiveNumber)->capture_default_str()->group(calib);
  app.add_option("--time-offset-tolerance-s", c.time_offset_tolerance_s, "trust tolerance of the time offset")
      ->check(CLI::PositiveNumber)->capture_default_str()->group(calib);
  app.add_option("--window", c.window, "sliding-window length in keyframes")
      ->check(CLI::Range(4, 100000))->capture_default_str()->group(calib);

  auto* outputs = "Outputs";
  app.add_option("--output,-o", c.output, "result file written on SIGINT/SIGTERM (default obscal_result.yaml, "
                                          "or .json with --json)")->group(outputs);
  app.add_flag("--json", c.json, "write the result as JSON instead of YAML")->group(outputs);
  app.add_flag("--quiet,-q", c.quiet, "print only errors")->group(outputs);
  app.add_flag("--verbose,-v", c.verbose, "print every status as it is published")->group(outputs);
}

void validate(const LiveConfig& c) {
  if (c.time_offset_search.size() != 2 || !(c.time_offset_search[0] < c.time_offset_search[1])) {
    throw InvalidArgument("--time-offset-search needs 'min max' with min < max");
  }
  if (c.quiet && c.verbose) throw InvalidArgument("--quiet and --verbose exclude each other");
  const std::string& global = c.global_kind == "position" ? c.live.global_position_channel : c.live.global_channel;
  if (c.live.local_channel.empty() || global.empty()) throw InvalidArgument("channel names must not be empty");
  if (c.live.local_channel == global) throw InvalidArgument("--local-channel and the global channel must differ");
  if (c.live.status_channel == c.live.local_channel || c.live.status_channel == global) {
    throw InvalidArgument("--status-channel must differ from the input channels");
  }
}

CalibratorOptions toCalibratorOptions(const LiveConfig& c) {
  CalibratorOptions o;
  o.global_kind = c.global_kind == "position" ? GlobalSensorKind::kPosition : GlobalSensorKind::kPose;
  if (!c.initial_extrinsic.empty()) {
    const auto& e = c.initial_extrinsic;
    const Eigen::Quaterniond q(e[6], e[3], e[4], e[5]);
    try {
      o.prior_T_bc = SE3(SO3::fromQuaternion(q, 1e-3), Eigen::Vector3d(e[0], e[1], e[2]));
    } catch (const InvalidArgument& error) {
      throw InvalidArgument(std::string("--initial-extrinsic: ") + error.what());
    }
  }
  o.prior_tau_bc_s = c.initial_time_offset_s;
  o.initialise_from_data = !c.no_initialisation;
  o.time_offset_search_min_s = c.wide_time_offset_search ? -600.0 : c.time_offset_search[0];
  o.time_offset_search_max_s = c.wide_time_offset_search ? 600.0 : c.time_offset_search[1];
  o.local_rotation_noise_rad_per_sqrt_s = c.local_rotation_noise;
  o.local_translation_noise_m_per_sqrt_s = c.local_translation_noise;
  o.global_rotation_noise_rad = c.global_rotation_noise;
  o.global_translation_noise_m = c.global_translation_noise;
  o.tolerances.rotation_rad = c.rotation_tolerance_deg * M_PI / 180.0;
  o.tolerances.translation_m = c.translation_tolerance_m;
  o.tolerances.time_s = c.time_offset_tolerance_s;
  o.window_keyframes = static_cast<std::size_t>(c.window);
  return o;
}

}  // namespace obscal::tools
