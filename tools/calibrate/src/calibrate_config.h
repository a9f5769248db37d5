// The configuration of obscal_calibrate: every command-line option (and YAML config key, same
// names) and its translation into the calibrator's options.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "obscal/calib/calibrator_options.h"

namespace obscal::tools {

struct CalibrateConfig {
  // Inputs: files...
  std::string local_file, local_format = "auto";
  std::string global_file, global_format = "auto";
  std::string global_position_file;
  // ...or a bag.
  std::string bag;
  std::string local_topic, global_topic;
  std::string local_parent_frame, local_child_frame, global_parent_frame, global_child_frame;
  bool use_record_time = false;
  bool skip_invalid = false;

  // Calibration.
  std::vector<double> initial_extrinsic;  // x y z qx qy qz qw (body <- sensor)
  double initial_time_offset_s = 0.0;
  std::vector<double> time_offset_search{-5.0, 5.0};
  bool wide_time_offset_search = false;  // [-600 s, 600 s] for clocks minutes apart
  bool no_initialisation = false;
  double local_rotation_noise = 1e-3, local_translation_noise = 2e-3;
  double global_rotation_noise = 2e-3, global_translation_noise = 5e-3;
  double rotation_tolerance_deg = 0.5, translation_tolerance_m = 0.02, time_offset_tolerance_s = 0.002;
  int window = 100;

  // Outputs.
  std::string output;  // default obscal_result.yaml, or .json with --json
  bool json = false;
  std::string launch;
  std::string body_frame = "body", sensor_frame = "sensor";
  bool quiet = false, verbose = false;
};

// Registers every option on `app` (with the YAML config-file reader).
void addOptions(CLI::App& app, CalibrateConfig& config);

// Checks combinations CLI11 cannot express; throws InvalidArgument naming the options at fault.
void validate(const CalibrateConfig& config);

// The calibrator's options; `position_sensor` when the global stream has positions only.
CalibratorOptions toCalibratorOptions(const CalibrateConfig& config, bool position_sensor);

}  // namespace obscal::tools
