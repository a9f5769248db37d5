#include "obscal/cli/calibration_settings.h"

#include <cmath>
#include <tuple>
#include <utility>

#include "obscal/cli/shared_options.h"
#include "obscal/core/errors.h"

namespace obscal::cli {
namespace {

constexpr double kMaxTimeOffsetS = 86400.0;
constexpr int kMinWindowKeyframes = 4;
constexpr int kMaxSolverIterations = 100000;

std::pair<double, double> searchRange(const CalibrationSettings& c) {
  if (c.wide_time_offset_search) return {-kWideTimeOffsetSearchS, kWideTimeOffsetSearchS};
  return {c.time_offset_search[0], c.time_offset_search[1]};
}

}  // namespace

void addCalibrationOptions(CLI::App& app, CalibrationSettings& c) {
  const std::string group = "Calibration";
  addPriorOptions(app, c.initial_extrinsic, c.initial_time_offset_s, group,
                  "0, or the middle of a search range that excludes 0");
  addTimeOffsetSearchOptions(app, c.time_offset_search, c.wide_time_offset_search, group);
  app.add_flag("--no-initialisation", c.no_initialisation,
               "start from the prior instead of cross-correlation, hand-eye and least squares")->group(group);
  const std::string estimated = "estimated from the data";
  addLocalNoiseOptions(app, c.local_rotation_noise, c.local_translation_noise, group, estimated, &c.noise_given);
  addGlobalNoiseOptions(app, c.global_rotation_noise, c.global_translation_noise, group, estimated, &c.noise_given);
  addToleranceOptions(app, c.tolerances, group);
  app.add_option("--window", c.window, "sliding-window length in keyframes")
      ->check(CLI::Range(kMinWindowKeyframes, 100000))->capture_default_str()->group(group);
  app.add_option("--max-iterations", c.max_iterations,
                 "iterations of each window solve; a solve that reaches them still descending is reported as not "
                 "converged and trusts nothing")
      ->check(CLI::Range(1, kMaxSolverIterations))->capture_default_str()->group(group);
  app.add_flag("--metric-odometry", c.metric_odometry,
               "take the odometry's translation as metric: do not estimate its scale and scale drift")
      ->group(group);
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
  if (!c.initial_extrinsic.empty()) extrinsicFromNumbers(c.initial_extrinsic);
  for (const auto& [name, v] : {std::pair<const char*, double>{"--local-rotation-noise", c.local_rotation_noise},
                                {"--local-translation-noise", c.local_translation_noise},
                                {"--global-rotation-noise", c.global_rotation_noise},
                                {"--global-translation-noise", c.global_translation_noise},
                                {"--rotation-tolerance-deg", c.tolerances.rotation_rad},
                                {"--translation-tolerance-m", c.tolerances.translation_m},
                                {"--time-offset-tolerance-s", c.tolerances.time_s}}) {
    if (!(v > 0.0 && v < 1e6)) throw InvalidArgument(std::string(name) + " must be positive and finite");
  }
  if (c.window < kMinWindowKeyframes) {
    throw InvalidArgument("--window must be at least " + std::to_string(kMinWindowKeyframes) + " keyframes");
  }
  if (c.max_iterations < 1 || c.max_iterations > kMaxSolverIterations) {
    throw InvalidArgument("--max-iterations must be between 1 and " + std::to_string(kMaxSolverIterations));
  }
  // The estimate never leaves the search range, so the prior must lie in it.
  const auto [lo, hi] = searchRange(c);
  if (c.initial_time_offset_s && !(*c.initial_time_offset_s >= lo && *c.initial_time_offset_s <= hi)) {
    throw InvalidArgument("--initial-time-offset " + std::to_string(*c.initial_time_offset_s) +
                          " s lies outside the time-offset search range [" + std::to_string(lo) + ", " +
                          std::to_string(hi) + "] s: give a --time-offset-search range that contains it");
  }
}

CalibratorOptions toCalibratorOptions(const CalibrationSettings& c, GlobalSensorKind sensor) {
  CalibratorOptions o;
  o.global_kind = sensor;
  if (!c.initial_extrinsic.empty()) o.prior_T_bc = extrinsicFromNumbers(c.initial_extrinsic);
  std::tie(o.time_offset_search_min_s, o.time_offset_search_max_s) = searchRange(c);
  const bool zero_in_range = o.time_offset_search_min_s <= 0.0 && 0.0 <= o.time_offset_search_max_s;
  o.prior_tau_bc_s = c.initial_time_offset_s.value_or(
      zero_in_range ? 0.0 : 0.5 * (o.time_offset_search_min_s + o.time_offset_search_max_s));
  o.initialise_from_data = !c.no_initialisation;
  o.estimate_noise_from_data = !c.noise_given;
  o.local_rotation_noise_rad_per_sqrt_s = c.local_rotation_noise;
  o.local_translation_noise_m_per_sqrt_s = c.local_translation_noise;
  o.global_rotation_noise_rad = c.global_rotation_noise;
  o.global_translation_noise_m = c.global_translation_noise;
  o.tolerances = c.tolerances;
  o.window_keyframes = static_cast<std::size_t>(c.window);
  o.max_iterations = c.max_iterations;
  if (c.metric_odometry) o.odometry_scale = CalibratorOptions::OdometryScale::kKnown;
  return o;
}

}  // namespace obscal::cli
