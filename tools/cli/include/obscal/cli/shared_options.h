// The options every tool that has the concept spells the same way (docs/naming.md, "Command line"):
// one name, one unit and one meaning per concept, the engine's option structs the only source of
// defaults.
//
// Contract
//   Each add*Options registers its options on `app` in `group`, bound to the engine struct fields
//   the caller passes. The values those fields hold at the call are the defaults --help shows (and
//   the effective configuration prints), so a tool passes a default-constructed engine struct and
//   restates no number. Values are converted to the engine's units as they are parsed (deg -> rad).
//   Every noise level and tolerance must be > 0 and finite (CLI11 ValidationError naming the
//   option). When `estimated_note` is not empty the noise options show it instead of a default
//   (the calibrating tools estimate the levels from the data; the bound values are then the fixed
//   levels used when any one is given), and `*given` becomes true when any of them is given.
//   formatNumber prints a default with 12 significant digits ("0.5", "0.002", "1e-10").
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "obscal/core/se3.h"
#include "obscal/observability/parameters.h"

namespace obscal::cli {

// --rotation-tolerance-deg (deg), --translation-tolerance-m (m), --time-offset-tolerance-s (s).
void addToleranceOptions(CLI::App& app, ParameterTolerances& tolerances, const std::string& group);

// --global-rotation-noise (rad), --global-translation-noise (m): the global sensor's noise per
// measurement (for a measurement without a usable covariance).
void addGlobalNoiseOptions(CLI::App& app, double& rotation_rad, double& translation_m, const std::string& group,
                           const std::string& estimated_note = "", bool* given = nullptr);

// --local-rotation-noise (rad/sqrt(s)), --local-translation-noise (m/sqrt(s)): the odometry's
// random walk (the standard deviation of an increment over dt is noise * sqrt(dt)).
void addLocalNoiseOptions(CLI::App& app, double& rotation_rad_per_sqrt_s, double& translation_m_per_sqrt_s,
                          const std::string& group, const std::string& estimated_note = "", bool* given = nullptr);

// The half-width of --wide-time-offset-search, for clocks minutes apart (a tool setting, not an
// engine default: the engine's range is CalibratorOptions::time_offset_search_*).
constexpr double kWideTimeOffsetSearchS = 600.0;

// --time-offset-search MIN MAX (s; `range` holds the default, e.g. the engine's) and the flag
// --wide-time-offset-search ([-kWideTimeOffsetSearchS, kWideTimeOffsetSearchS]).
void addTimeOffsetSearchOptions(CLI::App& app, std::vector<double>& range, bool& wide, const std::string& group);

// --initial-extrinsic 'x y z qx qy qz qw' (T_body_sensor, body <- sensor; 7 numbers, as 7 words or
// one quoted word) and --initial-time-offset (s, t_body = t_sensor + offset): the prior, at which
// the directions the motion cannot determine stay. `time_offset_default` is --help's text for an
// unset offset.
void addPriorOptions(CLI::App& app, std::vector<double>& initial_extrinsic, std::optional<double>& initial_time_offset_s,
                     const std::string& group, const std::string& time_offset_default);

// The extrinsic of --initial-extrinsic's 7 numbers; InvalidArgument naming the option unless they
// are 7 finite numbers within +-1e6 and a unit quaternion (to 1e-3, then normalised).
SE3 extrinsicFromNumbers(const std::vector<double>& numbers);

// A CLI11 check: a finite number > 0, with a message that says so.
const CLI::Validator& positiveNumber();

std::string formatNumber(double value);

constexpr double kPi = 3.14159265358979323846;
constexpr double kRadiansPerDegree = kPi / 180.0;

}  // namespace obscal::cli
