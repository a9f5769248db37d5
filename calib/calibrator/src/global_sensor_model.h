// The global sensor's part of the calibrator (a strategy: pose sensor, with a camera seeing a
// target as its kTargetCorners form, and position sensor): everything that differs between the
// kinds of global measurement.
//
// Contract
//   A model owns the calibration's parameter storage and states its layout: calibrationBlocks()
//   lists the blocks in the tangent order of the gate (calibration_gate.h) and of the estimate's
//   covariance: the extrinsic (pose sensor: T_bc, 7 ambient / 6 tangent on the SE(3) manifold;
//   position sensor: the lever arm r_cb_b, 3 / 3), then the time offset tau_bc (1 / 1, seconds,
//   t_b = t_c + tau_bc). priorValues() gives the prior in the same layout (the pins hold
//   unobservable directions there). The model builds the factor of one measurement, its default
//   covariance from the noise levels, the analytic null directions of the motion classes in the
//   columns of its observability system (null_directions.h), the time-offset search on its signal
//   and the initial alignment of the worlds. Errors: the initialisation functions report refusals
//   in their results; nothing throws except InvalidArgument on a measurement of the wrong kind.
#pragma once

#include <deque>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include <ceres/cost_function.h>

#include <Eigen/Core>

#include "factor.h"
#include "obscal/calib/calibrator_options.h"
#include "obscal/calib/measurement_log.h"
#include "obscal/calib/noise_levels.h"
#include "obscal/core/body_twist.h"
#include "obscal/core/trajectory.h"
#include "obscal/initialization/time_offset.h"
#include "obscal/observability/motion_classes.h"
#include "obscal/observability/imu_sensor_systems.h"
#include "obscal/observability/null_directions.h"

namespace obscal::detail {

// The initial alignment of the odometry world to the global world, found at the initial offset.
struct WorldAlignment {
  bool ok = false;
  std::string reason;  // why not, when !ok
  SE3 T_ao;
  // The odometry's translation frame is estimated (RelativePoseInFrameCost): its translation
  // directions disagree with its rotations.
  bool translation_frame_free = false;
};

using GlobalMeasurements = std::deque<GlobalMeasurement>;

// The poses T_ac of pose measurements as a trajectory (stamps in c's clock).
Trajectory globalTrajectory(const GlobalMeasurements& globals);

class GlobalSensorModel {
 public:
  static std::unique_ptr<GlobalSensorModel> make(const CalibratorOptions& options);
  virtual ~GlobalSensorModel() = default;

  virtual GlobalSensorKind kind() const = 0;
  virtual std::vector<Block> calibrationBlocks() = 0;
  virtual std::vector<std::vector<double>> priorValues() const = 0;
  int calibrationTangentSize();
  double* timeOffset() { return tau_; }
  double timeOffsetValue() const { return tau_[0]; }
  // T_bc; for a position sensor the rotation is identity and the translation the lever arm.
  virtual SE3 extrinsic() const = 0;
  // Sets the extrinsic's value (a position sensor takes the translation as its lever arm).
  virtual void setExtrinsic(const SE3& T_bc) = 0;
  // Renormalises stored quaternions after a solve.
  virtual void normalise() = 0;

  // The factor of measurement `m` placed at body time t_k with the odometry twist there, on the
  // blocks (keyframe pose T_ab at t_k, then calibrationBlocks()).
  virtual std::shared_ptr<ceres::CostFunction> measurementCost(const GlobalMeasurement& m,
                                                               const Eigen::MatrixXd& covariance,
                                                               const BodyTwist& twist_k, Timestamp t_k) const = 0;
  // The same for an IMU keyframe, whose velocity v_ba_a is a state: blocks (T_ab at t_k, v_ba_a,
  // then calibrationBlocks()), with the keyframe's rate omega_ba_b (GlobalPoseAtVelocityCost).
  virtual std::shared_ptr<ceres::CostFunction> imuMeasurementCost(const GlobalMeasurement& m,
                                                                  const Eigen::MatrixXd& covariance,
                                                                  const Eigen::Vector3d& omega_ba_b,
                                                                  Timestamp t_k) const = 0;
  virtual Eigen::MatrixXd defaultCovariance(const NoiseLevels& noise) const = 0;
  virtual std::vector<NullDirection> nullDirections(const std::vector<MotionSample>& motion,
                                                    const MotionClassification& classes) const = 0;
  // With an IMU body: the null directions of the IMU configuration (D for a pose sensor, E for a
  // position sensor; imu_null_directions.h) of a window whose world is gravity-aligned, and the
  // column where their calibration part starts.
  virtual std::vector<NullDirection> imuNullDirections(const ImuSensorWindow& window, const MotionClassification& classes,
                                                       const MotionTolerances& tolerances) const = 0;
  virtual int imuCalibrationColumn() const = 0;
  // The tolerances within which the estimated body motion over `span_s` seconds is held to satisfy
  // a motion constraint: the trust tolerances, widened where this sensor leaves the estimated
  // motion as uncertain as the odometry's drift (a tilt within that drift is no evidence of
  // rotation off a plane).
  virtual MotionTolerances motionTolerances(const ParameterTolerances& tolerances, const NoiseLevels& noise,
                                            double span_s) const = 0;

  // The initialisation's time-offset search on this sensor's signal, named by signalName().
  virtual TimeOffsetEstimate searchTimeOffset(const Trajectory& local, const GlobalMeasurements& globals) const = 0;
  virtual const char* signalName() const = 0;
  // Aligns the worlds at the offset tau and sets the initial extrinsic (from the data when the
  // options say so, else the prior); appends what it did to `notes`.
  virtual WorldAlignment initialise(const Trajectory& local, const GlobalMeasurements& globals, double tau_bc_s,
                                    std::ostream& notes) = 0;
  virtual NoiseLevels estimateNoise(const std::vector<NoiseSample>& samples, const SE3& T_ao,
                                    const NoiseLevels& given, const NoiseFitOptions& fit) const = 0;
  // With an IMU body: the levels of this sensor's own noise that its measurements show by
  // themselves (a camera's pixel noise from its images' target poses), the others as given; a
  // sensor that shows none returns `given`. `note` says what was estimated.
  virtual NoiseLevels estimateOwnNoise(const GlobalMeasurements& globals, const NoiseLevels& given,
                                       std::string* note) const {
    (void)globals;
    (void)note;
    return given;
  }

 protected:
  explicit GlobalSensorModel(const CalibratorOptions& options) : options_(options) { tau_[0] = options.prior_tau_bc_s; }
  TimeOffsetSearch searchRange() const { return {options_.time_offset_search_min_s, options_.time_offset_search_max_s}; }

  const CalibratorOptions& options_;
  double tau_[1];
};

std::unique_ptr<GlobalSensorModel> makePoseSensorModel(const CalibratorOptions& options);
std::unique_ptr<GlobalSensorModel> makePositionSensorModel(const CalibratorOptions& options);

}  // namespace obscal::detail
