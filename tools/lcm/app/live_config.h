// The command line of obscal_lcm_live. Calibration options carry obscal_calibrate's names and
// meanings (tools/calibrate/src/calibrate_config.cpp); the LCM options are this tool's own.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "obscal/calib/calibrator_options.h"
#include "obscal/lcm/live_node.h"

namespace obscal::tools {

struct LiveConfig {
  // LCM.
  std::string lcm_url;  // empty: LCM's default (LCM_DEFAULT_URL or udpm://239.255.76.67:7667?ttl=0)
  lcm_bridge::LiveOptions live;
  std::string global_kind = "pose";
  double idle_timeout_s = 0.0;

  // Calibration (obscal_calibrate's options).
  std::vector<double> initial_extrinsic;  // x y z qx qy qz qw (body <- sensor)
  double initial_time_offset_s = 0.0;
  std::vector<double> time_offset_search{-5.0, 5.0};
  bool wide_time_offset_search = false;
  bool no_initialisation = false;
  double local_rotation_noise = 1e-3, local_translation_noise = 2e-3;
  double global_rotation_noise = 2e-3, global_translation_noise = 5e-3;
  double rotation_tolerance_deg = 0.5, translation_tolerance_m = 0.02, time_offset_tolerance_s = 0.002;
  int window = 100;

  // Outputs.
  std::string output;
  bool json = false;
  bool quiet = false, verbose = false;
};

void addOptions(CLI::App& app, LiveConfig& config);
// Checks what CLI11 cannot express; throws InvalidArgument naming the options at fault.
void validate(const LiveConfig& config);
CalibratorOptions toCalibratorOptions(const LiveConfig& config);

}  // namespace obscal::tools
