// Everything the HTML calibration report shows, as plain data (no ROS, no LCM, no calibrator):
// the tools fill it from what they have, html_report.h renders it.
//
// Contract
//   - Strings may come from input (file names, topics, frame names, reasons quoting data): the
//     renderer escapes every one of them; callers pass them verbatim.
//   - Numbers are in the units the struct names (display units: deg, cm, ms, s). Non-finite values
//     are allowed where a field says so (an unobservable standard deviation is +inf).
//   - Every section except the parameter table is optional. An empty std::optional means "this tool
//     has no such data"; the report then shows the section with "not available: <reason>", taken
//     from the matching *_unavailable string (which should say why). A section is never faked.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace obscal::report {

// One calibration parameter block as in the result file (docs/calibrate.md "parameters").
struct ParameterRow {
  std::string name;     // "extrinsic_rotation", "extrinsic_translation", "time_offset"
  std::string verdict;  // "observable", "weakly_observable", "unobservable", "not_applicable"
  bool trusted = false;
  std::string unit;                // display unit of value, stddev and tolerance ("deg", "cm", "ms")
  std::vector<double> value;       // the estimate per axis; empty when the tool has none (degeneracy)
  std::vector<double> stddev;      // per axis; +inf along unobservable directions
  double tolerance = 0.0;
  std::vector<Eigen::Vector3d> unobservable_directions;  // unit vectors (body frame), may be empty
  std::string reason;  // why it is not trusted (empty when trusted)
  std::string advice;  // what motion would fix it
};

// A trajectory in one common world frame: positions (m) over time (s, relative to the report's t0).
struct Track {
  std::string label;  // e.g. "global sensor (measured)", "local, aligned by the estimate"
  std::vector<double> t_s;
  std::vector<Eigen::Vector3d> position_m;
};

struct TrajectorySection {
  std::string note;  // how the tracks were aligned
  std::vector<Track> tracks;
};

// A residual over time; `outlier[k]` marks samples the calibrator down-weights or rejects.
struct ResidualSeries {
  std::string label;  // "rotation", "position", "reprojection"
  std::string unit;   // "deg", "cm", "px"
  std::vector<double> t_s;
  std::vector<double> value;
  std::vector<bool> outlier;  // same length as value
};

struct ResidualSection {
  std::string note;          // what the residual is (model, alignment)
  std::string outlier_rule;  // when a sample counts as an outlier
  std::vector<ResidualSeries> series;
};

// Normalised cross-correlation of the time-offset initialisation against the shift tau.
struct CorrelationCurve {
  std::vector<double> tau_s;
  std::vector<double> ncc;
  double chosen_tau_s = 0.0;
  double chosen_ncc = 0.0;
  std::optional<double> runner_up_tau_s;  // the best separate peak, if any
  std::optional<double> runner_up_ncc;
  std::string note;  // which signal was correlated, the decision (accepted / refused and why)
};

// Posterior standard deviation of each calibration block per analysis window.
struct ObservabilityWindow {
  double start_s = 0.0;
  double end_s = 0.0;
  std::vector<std::string> motion_classes;  // e.g. "one_axis_rotation"; "general" when none holds
  std::vector<double> stddev;               // per block (largest axis, block's unit); +inf: unobservable
};

struct ObservabilitySection {
  std::string note;                     // what the windows are and what is assumed
  std::vector<std::string> block_names;  // e.g. "extrinsic_rotation"
  std::vector<std::string> block_units;  // "deg", "cm", "ms"
  std::vector<double> tolerances;        // per block, in block_units
  std::vector<ObservabilityWindow> windows;
};

// One estimate of a block (a half or the whole) with its covariance, in the block's unit.
struct BlockEstimate {
  std::string label;  // "first half", "second half", "whole"
  Eigen::VectorXd value;
  Eigen::MatrixXd covariance;  // value.size() square; may hold +inf on unobservable axes
};

struct ConsistencyBlock {
  std::string name;
  std::string unit;
  std::vector<std::string> axes;         // axis names, e.g. {"x", "y", "z"}
  std::vector<BlockEstimate> estimates;  // first half, second half, whole
  std::optional<double> distance_sigma;  // Mahalanobis distance of the halves' difference, if judged
  std::string verdict;                   // "consistent", "inconsistent: ...", "not judged: ..."
};

struct ConsistencySection {
  std::string note;  // the check's summary line (as in the result file)
  double first_half_start_s = 0.0, first_half_end_s = 0.0, second_half_end_s = 0.0;
  std::vector<ConsistencyBlock> blocks;
};

// What was read, used and rejected, per stream, plus the calibrator's counts.
struct InputStreamSummary {
  std::string role;    // "local", "global"
  std::string source;  // file, or "bag [topic]", or an LCM channel
  std::vector<std::pair<std::string, std::string>> facts;  // label -> value, shown in this order
};

struct InputSummary {
  std::vector<InputStreamSummary> streams;
  std::vector<std::pair<std::string, std::string>> counts;  // e.g. calibrator counts
};

struct ReportData {
  std::string title;      // e.g. "obscal_calibrate: run.bag"
  std::string tool;       // "obscal_calibrate", "obscal_degeneracy", ...
  std::string version;    // obscal version string
  std::string status;     // the calibrator's status line
  bool valid = true;      // an estimate (or an analysis) was formed
  bool all_trusted = false;
  std::vector<ParameterRow> parameters;

  std::optional<TrajectorySection> trajectories;
  std::string trajectories_unavailable;
  std::optional<ResidualSection> residuals;
  std::string residuals_unavailable;
  std::optional<CorrelationCurve> time_offset;
  std::string time_offset_unavailable;
  std::optional<ObservabilitySection> observability;
  std::string observability_unavailable;
  std::optional<ConsistencySection> consistency;
  std::string consistency_unavailable;
  std::optional<InputSummary> input;
  std::string input_unavailable;
};

}  // namespace obscal::report
