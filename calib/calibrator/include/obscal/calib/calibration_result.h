// What the calibrator reports: the estimate, its covariance, and a verdict per parameter block.
//
// Blocks: extrinsic rotation (3, rad, in the perturbation C_bc = Exp(dphi) Cbar_bc), extrinsic
// translation (3, m, r_cb_b; for a global position sensor this is the lever arm), time offset
// (1, s, tau_bc with t_b = t_c + tau_bc). A global position sensor has no extrinsic rotation block.
//
// Verdicts (docs/derivations.md (D40)):
//   kObservable        the data determine every axis of the block to within its tolerance;
//   kWeaklyObservable  determined, but some axis' posterior standard deviation exceeds the tolerance;
//   kUnobservable      the motion leaves a direction of the block undetermined (structurally null,
//                      independent of noise); that direction is held at its prior value.
// Only kObservable blocks are `trusted`. `reason` says what limits the block and `advice` what motion
// would remove the limitation.
#pragma once

#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "obscal/calib/noise_levels.h"
#include "obscal/core/se3.h"
#include "obscal/core/time.h"
#include "obscal/initialization/time_offset.h"
#include "obscal/observability/observability_analysis.h"  // Verdict, verdictName

namespace obscal {

struct ParameterReport {
  std::string name;  // "extrinsic_rotation", "extrinsic_translation", "time_offset"
  Verdict verdict = Verdict::kUnobservable;
  bool trusted = false;
  Eigen::VectorXd stddev;                         // per axis, in the block's units; +inf where unobservable
  std::vector<Eigen::VectorXd> unobservable_directions;  // unit vectors within the block (body frame)
  double tolerance = 0.0;                         // the trust tolerance used (block units)
  std::string reason;
  std::string advice;
};

struct MeasurementCounts {
  std::size_t local_accepted = 0;
  std::size_t global_accepted = 0;
  std::size_t rejected_non_finite = 0;
  std::size_t rejected_out_of_order = 0;
  std::size_t rejected_bad_covariance = 0;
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
  std::vector<std::pair<std::string, double>> distances_sigma;
};

struct CalibrationEstimate {
  bool valid = false;   // false until the calibrator has been initialised; see `status`
  std::string status;   // e.g. "initialised", "waiting for data: ...", "initialisation refused: ..."
  SE3 T_bc;             // for a position sensor: rotation identity, translation = lever arm
  double tau_bc_s = 0.0;
  // Covariance of (dphi_bc, dr_cb_b, dtau) (7x7), or of (dr_cb_b, dtau) (4x4) for a position sensor,
  // restricted to the observable directions (unobservable directions carry +inf on the diagonal).
  Eigen::MatrixXd covariance;
  std::vector<ParameterReport> parameters;
  MeasurementCounts counts;
  // The noise levels the factors used (estimated from the data, or as configured) and how.
  NoiseLevels noise;
  bool noise_estimated = false;
  ConsistencyResult consistency;
  // The initialisation's time-offset search (correlation curve, peak, runner-up), when it ran.
  std::optional<TimeOffsetEstimate> time_offset_search;
  bool allTrusted() const;
};

}  // namespace obscal
