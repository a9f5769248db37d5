// The observability gate (docs/derivations.md (D40)) of the calibrator.
//
// Two sources decide, in the tangent order (dphi_bc, dr_cb_b, dtau) for a global pose sensor or
// (dr_cb_b, dtau) for a global position sensor:
//   - which directions are unobservable: the analytic null directions of the motion classes the
//     data satisfy within physical tolerances (obscal::observability: Table 1 and (D51)-(D61) of docs/derivations.md, verified there),
//     projected onto the calibration; plus any direction that is numerically null in the
//     estimator's information (below kNullRelativeLevel of its largest eigenvalue, a level set by
//     floating-point precision). Classifying the motion within tolerances, rather than thresholding
//     the information, is what makes the verdict independent of the noise: a "planar" robot whose
//     roll and pitch jitter by noise still has its lever-arm height unobservable, although the
//     jitter leaves a small non-zero eigenvalue.
//   - how well the rest is known: the estimator's marginal information of the calibration (after
//     the body poses are eliminated), in tolerance units S I S with S = diag(tolerances); its
//     pseudo-inverse on the complement of the unobservable subspace is the reported covariance.
// Verdict per block: observability/block_verdict.h's reportBlock with kEstimatedCriterion on the held
// span and that covariance (unobservable if a held direction has a share above
// kEstimatedCriterion.null_share in the block; else weakly observable if some axis' standard
// deviation exceeds the tolerance; else observable). Axes touched by an unobservable direction
// report an infinite standard deviation. The report carries the causes (the analytic directions
// that move an unobservable block, the weak axes) for the tools to explain.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "obscal/calib/calibration_result.h"
#include "obscal/calib/calibrator_options.h"
#include "obscal/observability/null_directions.h"

namespace obscal {

struct GateResult {
  std::vector<ParameterReport> parameters;
  Eigen::MatrixXd covariance;                    // physical units, +inf on unobservable axes
  std::vector<Eigen::VectorXd> held_directions;  // orthonormal, in the tolerance-scaled calibration tangent
  Eigen::VectorXd scale;                         // S (the tolerances)
};

constexpr double kNullRelativeLevel = 1e-10;

// `analytic` are the null directions of the data's motion classes in the columns of the
// observability system, physical units, whose calibration columns start at `calibration_column`:
// kOdometrySystemCalibrationColumn for configurations A and B (pose_sensor_systems.h),
// ImuSensorColumns' extrinsic / lever-arm offsets for D and E (imu_sensor_systems.h).
constexpr int kOdometrySystemCalibrationColumn = 6;
GateResult applyObservabilityGate(const Eigen::MatrixXd& information, const std::vector<NullDirection>& analytic,
                                  GlobalSensorKind kind, const ParameterTolerances& tolerances,
                                  int calibration_column = kOdometrySystemCalibrationColumn);

}  // namespace obscal
