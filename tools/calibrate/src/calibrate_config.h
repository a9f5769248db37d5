// The configuration of obscal_calibrate: every command-line option (and YAML config key, same
// names) and its translation into the calibrator's options. The calibration options
// (CalibrationSettings) are shared with obscal_lcm_live and obscal_ros_node, so that every tool
// reads the same names with the same meaning.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "obscal/calib/calibrator_options.h"

namespace obscal::tools {

// Options of the calibration itself (group "Calibration" of every tool).
struct CalibrationSettings {
  std::vector<double> initial_extrinsic;  // x y z qx qy qz qw (body <- sensor)
  // Unset: 0, or the middle of the search range when 0 lies outside it.
  std::optional<double> initial_time_offset_s;
  std::vector<double> time_offset_search{-5.0, 5.0};
  bool wide_time_offset_search = false;  // [-600 s, 600 s] for clocks minutes apart
  bool no_initialisation = false;
  // Unset: estimated from the data (CalibratorOptions::estimate_noise_from_data).
  std::optional<double> local_rotation_noise, local_translation_noise;
  std::optional<double> global_rotation_noise, global_translation_noise;
  double rotation_tolerance_deg = 0.5, translation_tolerance_m = 0.02, time_offset_tolerance_s = 0.002;
  int window = 100;
};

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

  CalibrationSettings calibration;
  bool no_consistency_check = false;  // skip the split-half check (consistency_check.h)

  // Outputs.
  std::string output;  // default obscal_result.yaml, or .json with --json
  bool json = false;
  std::string launch;
  std::string report;  // HTML report (docs/report.md), or empty
  std::string body_frame = "body", sensor_frame = "sensor";
  bool quiet = false, verbose = false;
};

// Registers the calibration options on `app` (group "Calibration").
void addCalibrationOptions(CLI::App& app, CalibrationSettings& settings);
// Checks what CLI11 cannot express; throws InvalidArgument naming the option at fault.
void validate(const CalibrationSettings& settings);
// The calibrator's options; `position_sensor` when the global stream has positions only.
CalibratorOptions toCalibratorOptions(const CalibrationSettings& settings, bool position_sensor);

// Registers every option of obscal_calibrate on `app` (with the YAML config-file reader).
void addOptions(CLI::App& app, CalibrateConfig& config);
// Checks combinations CLI11 cannot express; throws InvalidArgument naming the options at fault:
// also an output (-o, --launch) that is one of the input files, and non-finite or absurd numbers
// (time offsets beyond a day, noise or tolerances not positive and finite).
void validate(const CalibrateConfig& config);

}  // namespace obscal::tools
