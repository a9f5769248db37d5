// The options of the calibration itself, shared by obscal_calibrate, obscal_lcm_live and
// obscal_ros_node (group "Calibration" of each; the node reads them as ~parameters with
// underscores), and their translation into the calibrator's options.
//
// Contract
//   A default-constructed CalibrationSettings holds the engine's defaults (CalibratorOptions): no
//   number is restated here. addCalibrationOptions registers the shared options of
//   shared_options.h and --no-initialisation, --window, --max-iterations on it. validate checks what CLI11 cannot
//   (and what the node's parameters bypass) and throws InvalidArgument naming the option.
//   toCalibratorOptions: the noise levels are estimated from the data unless one is given
//   (noise_given); then all four are fixed, the ones not given at the engine's defaults.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "obscal/calib/calibrator_options.h"

namespace obscal::cli {

struct CalibrationSettings {
  std::vector<double> initial_extrinsic;  // x y z qx qy qz qw (body <- sensor); empty: identity
  // Unset: 0, or the middle of the search range when 0 lies outside it.
  std::optional<double> initial_time_offset_s;
  std::vector<double> time_offset_search{CalibratorOptions().time_offset_search_min_s,
                                         CalibratorOptions().time_offset_search_max_s};
  bool wide_time_offset_search = false;
  bool no_initialisation = false;
  // The fixed noise levels, used only when noise_given.
  double local_rotation_noise = CalibratorOptions().local_rotation_noise_rad_per_sqrt_s;
  double local_translation_noise = CalibratorOptions().local_translation_noise_m_per_sqrt_s;
  double global_rotation_noise = CalibratorOptions().global_rotation_noise_rad;
  double global_translation_noise = CalibratorOptions().global_translation_noise_m;
  bool noise_given = false;
  ParameterTolerances tolerances = CalibratorOptions().tolerances;
  int window = static_cast<int>(CalibratorOptions().window_keyframes);
  int max_iterations = CalibratorOptions().max_iterations;  // of each window solve
  bool metric_odometry = false;  // the odometry's scale is known (CalibratorOptions::OdometryScale::kKnown)
};

void addCalibrationOptions(CLI::App& app, CalibrationSettings& settings);
void validate(const CalibrationSettings& settings);
// `position_sensor` when the global stream has positions only.
CalibratorOptions toCalibratorOptions(const CalibrationSettings& settings, GlobalSensorKind sensor);

}  // namespace obscal::cli
