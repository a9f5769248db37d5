// The command line of obscal_lcm_live. The calibration options are obscal_calibrate's own
// (cli::addCalibrationOptions); the LCM options are this tool's; --config reads them from YAML.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "obscal/calib/calibrator_options.h"
#include "obscal/cli/calibration_settings.h"
#include "obscal/lcm/live_node.h"

namespace obscal::tools {

struct LiveConfig {
  // LCM.
  std::string lcm_url;  // empty: LCM's default (LCM_DEFAULT_URL or udpm://239.255.76.67:7667?ttl=0)
  lcm_bridge::LiveOptions live;
  std::string global_kind = "pose";
  std::string body_kind = "odometry";  // odometry (--local-channel) or imu (--imu-channel)
  std::string imu_config;              // the IMU's noise densities (Kalibr imu.yaml, EuRoC sensor.yaml)
  double idle_timeout_s = 0.0;

  // Calibration: obscal_calibrate's options (tools/cli).
  cli::CalibrationSettings calibration;

  // Outputs.
  std::string output;
  std::string report;  // HTML report written at shutdown (docs/report.md), or empty
  bool json = false;
  bool quiet = false, verbose = false;
};

void addOptions(CLI::App& app, LiveConfig& config);
// Checks what CLI11 cannot express; throws InvalidArgument naming the options at fault.
void validate(const LiveConfig& config);
CalibratorOptions toCalibratorOptions(const LiveConfig& config);

}  // namespace obscal::tools
