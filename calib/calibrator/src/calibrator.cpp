// The calibrator's public API (calibrator.h): construction, the intake of each measurement (checked
// for its kind, finiteness and order, and counted by its reason when refused), the estimate. The
// engine behind it is calibrator_impl.h.
#include "obscal/calib/calibrator.h"

#include "calibrator_impl.h"

namespace obscal {

Calibrator::Calibrator(const CalibratorOptions& options) : impl_(nullptr) {
  detail::validateOptions(options);
  impl_ = std::make_unique<Impl>(options);
}

Calibrator::~Calibrator() = default;

MeasurementStatus Calibrator::addLocalPose(Timestamp t_ns, const SE3& T_ob) {
  Impl& s = *impl_;
  if (s.imuBody()) throw InvalidArgument("Calibrator: configured for an IMU body, got a local pose");
  if (!T_ob.translation().allFinite() || !T_ob.rotation().matrix().allFinite()) {
    ++s.counts.rejected_non_finite;
    return {false, "local pose is not finite"};
  }
  if (!s.local.empty() && t_ns <= s.local.backTime()) {
    ++s.counts.rejected_out_of_order;
    return {false, "local pose stamp " + std::to_string(t_ns) + " ns is not after the previous one"};
  }
  s.local.push({t_ns, T_ob});
  if (s.options.consistency_check) s.log.local.push_back({t_ns, T_ob});
  ++s.counts.local_accepted;
  if (s.initialised) s.processPending(false);
  return {true, {}};
}

MeasurementStatus Calibrator::addImu(Timestamp t_ns, const ImuSample& sample) {
  Impl& s = *impl_;
  if (!s.imuBody()) throw InvalidArgument("Calibrator: configured for a local odometry body, got an IMU sample");
  if (!sample.gyro.allFinite() || !sample.accel.allFinite()) {
    ++s.counts.rejected_non_finite;
    return {false, "IMU sample is not finite"};
  }
  if (!s.imu.empty() && t_ns <= s.imu.backTime()) {
    ++s.counts.rejected_out_of_order;
    return {false, "IMU stamp " + std::to_string(t_ns) + " ns is not after the previous one"};
  }
  s.imu.push({t_ns, sample});
  if (s.options.consistency_check) s.log.imu.push_back({t_ns, sample});
  ++s.counts.local_accepted;
  if (s.initialised) s.processPending(false);
  return {true, {}};
}

MeasurementStatus Calibrator::addGlobalPose(Timestamp t_c_ns, const SE3& T_ac, const Matrix6d* covariance) {
  Impl& s = *impl_;
  if (s.model->kind() != GlobalSensorKind::kPose) {
    throw InvalidArgument("Calibrator: configured for a global position sensor, got a pose");
  }
  if (s.options.pose_residuals == PoseResiduals::kTargetCorners) {
    throw InvalidArgument("Calibrator: configured for a camera against a target, got a pose (use addTargetCorners)");
  }
  if (!T_ac.translation().allFinite() || !T_ac.rotation().matrix().allFinite()) {
    ++s.counts.rejected_non_finite;
    return {false, "global pose is not finite"};
  }
  return s.addGlobal({t_c_ns, T_ac, Eigen::Vector3d::Zero(), covariance ? Eigen::MatrixXd(*covariance) : Eigen::MatrixXd(), {}});
}

MeasurementStatus Calibrator::addGlobalPosition(Timestamp t_c_ns, const Eigen::Vector3d& r_ca_a,
                                                const Eigen::Matrix3d* covariance) {
  Impl& s = *impl_;
  if (s.model->kind() != GlobalSensorKind::kPosition) {
    throw InvalidArgument("Calibrator: configured for a global pose sensor, got a position");
  }
  if (!r_ca_a.allFinite()) {
    ++s.counts.rejected_non_finite;
    return {false, "global position is not finite"};
  }
  return s.addGlobal({t_c_ns, SE3(), r_ca_a, covariance ? Eigen::MatrixXd(*covariance) : Eigen::MatrixXd(), {}});
}

MeasurementStatus Calibrator::addTargetCorners(Timestamp t_c_ns, const std::vector<CornerObservation>& corners) {
  Impl& s = *impl_;
  if (s.options.pose_residuals != PoseResiduals::kTargetCorners) {
    throw InvalidArgument("Calibrator: not configured for a camera against a target (pose_residuals kTargetCorners)");
  }
  std::string refusal;
  std::optional<GlobalMeasurement> m = detail::targetImageMeasurement(t_c_ns, corners, *s.options.target_camera, &refusal);
  if (!m) {
    ++s.counts.rejected_bad_target_view;
    return {false, refusal};
  }
  return s.addGlobal(std::move(*m));
}

CalibrationEstimate Calibrator::estimate(ConsistencyRefresh refresh) { return impl_->estimate(refresh); }
const MeasurementCounts& Calibrator::counts() const { return impl_->counts; }
bool Calibrator::initialised() const { return impl_->initialised; }
const CalibratorOptions& Calibrator::options() const { return impl_->options; }

}  // namespace obscal
