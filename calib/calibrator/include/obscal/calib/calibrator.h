// The sliding-window calibrator: extrinsic T_bc and time offset tau_bc between a local odometry
// sensor (body b, poses T_ob in its odometry frame o) and a global pose sensor (T_ac) or a global
// position sensor (r_ca_a, e.g. GPS), gated by observability. docs/derivations.md (D31)-(D45), docs/calibrator.md.
//
// Streaming contract
//   Measurements are fed one at a time, each stream in time order (the two streams may interleave
//   arbitrarily); estimate() may be called at any time. Every add* call returns whether the
//   measurement was accepted and, if not, why; rejected measurements are counted by reason and
//   never reach the estimate (non-finite values, non-unit rotations, a stamp not after the
//   previous one of its stream, a covariance that is not symmetric positive definite).
//   Invalid options throw InvalidArgument from the constructor.
//
// Method
//   Until initialised, measurements are buffered. Initialisation (after
//   options.initialisation_duration_s of overlapping data, or at the first estimate()) takes the
//   time offset by cross-correlating rotation rates (speeds for a position sensor), the rotation by
//   hand-eye alignment, the translation and the odometry-to-world alignment by linear least
//   squares (calib/initialization); an estimate that the data cannot support falls back to the
//   prior, and the gate then says so. Afterwards each global measurement stamped t_c becomes a
//   keyframe at body time t_k = t_c + tau_init, whose body pose T_ab_k is a state; consecutive
//   keyframes are tied by the odometry increment (RelativePoseCost, random-walk noise), and the
//   global measurement enters through GlobalPoseCost / GlobalPositionCost with the first-order time
//   shift and a Huber loss. When the window exceeds window_keyframes plus half of it, the window is
//   solved and its oldest half marginalised into a linear prior (Schur complement), so information
//   about T_bc and tau accumulates over all data at a bounded cost per measurement.
//   estimate() solves the window, computes the calibration's marginal information and applies the
//   observability gate (calibration_gate.h): structurally unobservable directions are then held at
//   the prior by a stiff constraint and the window re-solved; the estimate carries the covariance
//   and the per-block verdicts. Noise levels are estimated from the data at initialisation
//   (noise_levels.h) unless fixed, keyframes are at least the slower stream's sample period apart,
//   the time offset stays inside the search range, a failed solve gives an invalid estimate and
//   one stopped at the iteration limit trusts nothing, and the split-half consistency check runs on
//   the calibrator's own log of the measurements (consistency_check.h).
//
// IMU body (options.body_kind = kImu, addImu instead of addLocalPose; docs/calibrator.md "The IMU
// as the body"): keyframes also carry velocity and biases, consecutive ones are tied by the
// preintegrated IMU increment (imu_cost_functions.h) on an estimated gravity tilt, the
// initialisation correlates the gyro's rotation rates (pose sensor) and aligns its dead-reckoned
// attitude, and the gate reads the IMU configurations' null directions (imu_null_directions.h).
// A camera against a calibration target (pose_residuals kTargetCorners, addTargetCorners) is a
// pose sensor in the target's frame to all of this but its factor: each image's corners are
// reprojected (TargetCornersAtVelocityCost), their camera pose only initialises.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "obscal/calib/calibration_result.h"
#include "obscal/calib/calibrator_options.h"
#include "obscal/core/se3.h"
#include "obscal/core/time.h"
#include "obscal/models/corner_observation.h"
#include "obscal/models/global_pose.h"
#include "obscal/stm/imu_state.h"

namespace obscal {

struct MeasurementStatus {
  bool accepted = false;
  std::string reason;  // empty when accepted
};

// kFresh: a final result on everything received (global samples still waiting for local data
// beyond them are placed with what there is, and the split-half check runs afresh). kIfStale: an
// intermediate estimate for live updates (waiting samples keep waiting; the last split-half check is
// reused until the data have grown by a quarter).
enum class ConsistencyRefresh { kIfStale, kFresh };

class Calibrator {
 public:
  explicit Calibrator(const CalibratorOptions& options);
  ~Calibrator();
  Calibrator(const Calibrator&) = delete;
  Calibrator& operator=(const Calibrator&) = delete;

  // The body stream: local odometry poses (options.body_kind kOdometry) or IMU samples (kImu); the
  // other kind throws InvalidArgument.
  MeasurementStatus addLocalPose(Timestamp t_ns, const SE3& T_ob);
  MeasurementStatus addImu(Timestamp t_ns, const ImuSample& sample);
  // Covariance in the order of globalPoseError (rotation, position); nullptr: options' default.
  MeasurementStatus addGlobalPose(Timestamp t_c_ns, const SE3& T_ac, const Matrix6d* covariance = nullptr);
  MeasurementStatus addGlobalPosition(Timestamp t_c_ns, const Eigen::Vector3d& r_ca_a,
                                      const Eigen::Matrix3d* covariance = nullptr);
  // One image of the target (options.pose_residuals kTargetCorners), stamped in the camera's clock:
  // its detected corners. An image whose camera pose cannot be found from its corners
  // (estimateTargetPose: too few, degenerate, ambiguous, too large a reprojection error) is
  // refused with that reason, counted as rejected_bad_target_view; so are corner ids the target
  // lacks, listed twice, or non-finite pixels.
  MeasurementStatus addTargetCorners(Timestamp t_c_ns, const std::vector<CornerObservation>& corners);

  // With options.consistency_check, the estimate also passes the split-half check
  // (consistency_check.h): blocks whose halves disagree are untrusted, in every front end alike.
  CalibrationEstimate estimate(ConsistencyRefresh refresh = ConsistencyRefresh::kFresh);
  // True once the calibrator has initialised itself from the data (after
  // options.initialisation_duration_s of overlap). estimate() before that forces initialisation
  // on whatever data it holds; live tools wait for this instead.
  bool initialised() const;
  const MeasurementCounts& counts() const;
  const CalibratorOptions& options() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace obscal
