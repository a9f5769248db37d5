// What the calibrator reports: the estimate, its covariance, and a verdict per parameter block.
//
// Blocks: extrinsic rotation (3, rad, in the perturbation C_bc = Exp(dphi) Cbar_bc), extrinsic
// translation (3, m, r_cb_b; for a global position sensor this is the lever arm), time offset
// (1, s, tau_bc with t_b = t_c + tau_bc). A global position sensor has no extrinsic rotation block.
//
// Verdicts (docs/derivations.md (D40); the rule: observability/block_verdict.h with kEstimatedCriterion):
//   kObservable        the data determine every axis of the block to within its tolerance;
//   kWeaklyObservable  determined, but some axis' posterior standard deviation exceeds the tolerance;
//   kUnobservable      the motion leaves a direction of the block undetermined (structurally null,
//                      independent of noise); that direction is held at its prior value.
// Only kObservable blocks are `trusted`, unless the solve stopped early or the split-half check
// rejects them. The report says why in structured form (the causes below); the tools turn it into
// the reason and advice users read (tools/output/verdict_text.h).
#pragma once

#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "obscal/calib/calibrator_options.h"  // GlobalSensorKind
#include "obscal/calib/noise_levels.h"
#include "obscal/calib/reprojection_statistics.h"
#include "obscal/core/se3.h"
#include "obscal/core/time.h"
#include "obscal/initialization/time_offset.h"
#include "obscal/observability/block_verdict.h"  // Verdict, verdictName, WeakDirection
#include "obscal/observability/null_directions.h"
#include "obscal/observability/parameters.h"  // CalibrationBlock

namespace obscal {

// The split-half check's rejection of a block (consistency_check.h).
struct HalvesDisagreement {
  double distance_sigma = 0.0;  // Mahalanobis distance of the halves' estimates
  Eigen::VectorXd difference;   // first half - second half, block units
};

struct ParameterReport {
  CalibrationBlock block = CalibrationBlock::kTimeOffset;  // calibrationBlockName gives the output key
  int offset = 0;  // first row and column of the block in CalibrationEstimate::covariance
  Verdict verdict = Verdict::kUnobservable;
  bool trusted = false;
  Eigen::VectorXd stddev;                         // per axis, in the block's units; +inf where unobservable
  std::vector<Eigen::VectorXd> unobservable_directions;  // unit vectors within the block (body frame)
  double tolerance = 0.0;                         // the trust tolerance used (block units)
  // Why: for kUnobservable, the analytic null directions of the motion classes that move the block
  // (in the order found, repeats possible; none when the information alone is numerically null);
  // for kWeaklyObservable, the unit axes whose standard deviation exceeds the tolerance, worst first.
  std::vector<NullDirection> unobservable_causes;
  std::vector<WeakDirection> weak_axes;
  // Why not trusted beyond the verdict: the split-half check's rejection, or the solver's note when
  // the solve stopped at its iteration limit (then nothing is trusted).
  std::optional<HalvesDisagreement> halves_disagreement;
  std::string solver_issue;
};

struct MeasurementCounts {
  std::size_t local_accepted = 0;
  std::size_t global_accepted = 0;
  std::size_t rejected_non_finite = 0;
  std::size_t rejected_out_of_order = 0;
  std::size_t rejected_bad_covariance = 0;
  std::size_t rejected_bad_target_view = 0;     // target images whose camera pose was not found
  std::size_t rejected_outside_local_span = 0;  // global samples with no local data at their body time
  std::size_t rejected_in_local_gap = 0;        // global samples in a gap of the local stream
  std::size_t skipped_between_keyframes = 0;  // closer to the previous keyframe than the spacing
  std::size_t keyframes = 0;
  std::size_t marginalized = 0;
};

struct CalibrationEstimate;

// The outcome of the split-half consistency check (consistency_check.h).
struct ConsistencyResult {
  bool checked = false;  // false when not asked for, or a half could not be calibrated on its own
  std::string note;      // why it was not checked, or the distances per block
  int blocks_rejected = 0;
  // When checked: the halves' estimates (first, second), the split times of the global stream,
  // and per judged block the Mahalanobis distance of the halves in standard deviations.
  std::vector<CalibrationEstimate> halves;
  Timestamp begin_ns = 0, middle_ns = 0, end_ns = 0;
  std::vector<std::pair<CalibrationBlock, double>> distances_sigma;
};

struct OdometryScaleEstimate {
  double error = 0.0;          // a: the scale at the origin is 1 + a
  double drift_per_min = 0.0;  // b: its change per minute
  Timestamp origin_ns = 0;     // body time of the first keyframe
  // Standard deviations of a and b (the calibration's held directions fixed at the prior).
  double error_stddev = 0.0;
  double drift_per_min_stddev = 0.0;
  double at(Timestamp t_ns) const { return 1.0 + error + drift_per_min * toSeconds(t_ns - origin_ns) / 60.0; }
};

struct CalibrationEstimate {
  bool valid = false;   // false until the calibrator has been initialised; see `status`
  std::string status;   // e.g. "initialised", "waiting for data: ...", "initialisation refused: ..."
  GlobalSensorKind sensor = GlobalSensorKind::kPose;  // which blocks there are (the header's list)
  SE3 T_bc;             // for a position sensor: rotation identity, translation = lever arm
  double tau_bc_s = 0.0;
  // Covariance of (dphi_bc, dr_cb_b, dtau) (7x7), or of (dr_cb_b, dtau) (4x4) for a position sensor,
  // restricted to the observable directions (unobservable directions carry +inf on the diagonal).
  Eigen::MatrixXd covariance;
  std::vector<ParameterReport> parameters;  // in covariance order, each with its offset
  MeasurementCounts counts;
  // The noise levels the factors used (estimated from the data, or as configured) and how.
  NoiseLevels noise;
  bool noise_estimated = false;
  // The odometry's translation frame eps (rad), when it was estimated: its translation increments
  // are turned by Exp(eps) against its attitude (docs/derivations.md (D33), (D45)); the extrinsic
  // rotation then rests on the rotations. A nuisance, reported without its uncertainty.
  std::optional<Eigen::Vector3d> odometry_translation_frame;
  ConsistencyResult consistency;
  // The initialisation's time-offset search (correlation curve, peak, runner-up), when it ran.
  std::optional<TimeOffsetEstimate> time_offset_search;
  // A camera against a target: the corners' reprojection errors at the estimate, over every image.
  std::optional<ReprojectionStatistics> reprojection;
  // The odometry's estimated scale s(t) = 1 + error + drift_per_min (t - origin) / 60 s, the factor
  // that makes its translation increments metric (0.98 for an odometry 2 % long; a nuisance,
  // CalibratorOptions::odometry_scale; docs/derivations.md (D33)), when it was estimated.
  std::optional<OdometryScaleEstimate> odometry_scale;
  bool allTrusted() const;
  // The block's report, or nullptr when the estimate has none (a position sensor's rotation).
  const ParameterReport* find(CalibrationBlock block) const;
};

}  // namespace obscal
