#include "imu_keyframe_start.h"

#include <optional>

namespace obscal::detail {

ImuKeyframeStart imuKeyframeStart(const ImuStream& imu, const SlidingWindow& window, const GlobalSensorModel& model,
                                  const CalibratorOptions& options, const SO3& C_ao, const GlobalMeasurement& m,
                                  Timestamp t_k) {
  ImuKeyframeStart out;
  ImuState& x = out.x;
  std::shared_ptr<ImuPreintegration>& increment = out.increment;
  std::optional<ImuState> previous;
  if (window.empty()) {
    x.X_ab = SE23(C_ao * imu.attitudeTrajectory(Eigen::Vector3d::Zero()).poseAt(t_k).rotation(),
                  Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  } else {
    previous = window.newestImuState();
    increment = imu.preintegrate(window.newestTime(), t_k, previous->b_gyro, previous->b_accel, options.imu_noise);
    x = increment->predict(*previous, window.gravity());
    if (imu.gapBetween(window.newestTime(), t_k)) increment.reset();
  }
  const bool increments = options.pose_residuals == PoseResiduals::kIncrements;
  if (increments && previous && increment && window.solved()) return out;  // the IMU's prediction
  const SE3 T_bc = model.extrinsic();
  SO3 C_ab = x.C_ab();
  Eigen::Vector3d r_ba_a;
  if (increments && previous) {
    // Before the first solve, or across a gap of the IMU data: the previous keyframe's state
    // moved by the sensor's increment.
    const SE3 T_ab = SE3(previous->C_ab(), previous->r_ba_a()) * T_bc *
                     (window.newestMeasurement().T_ac.inverse() * m.T_ac) * T_bc.inverse();
    C_ab = T_ab.rotation();
    r_ba_a = T_ab.translation();
  } else {
    if (model.kind() == GlobalSensorKind::kPose) C_ab = m.T_ac.rotation() * T_bc.rotation().inverse();
    const Eigen::Vector3d r_ca_a = model.kind() == GlobalSensorKind::kPose ? m.T_ac.translation() : m.r_ca_a;
    r_ba_a = r_ca_a - C_ab.act(T_bc.translation());
  }
  Eigen::Vector3d v_ba_a = x.v_ba_a();
  if (previous && increment) {
    const double dt = toSeconds(t_k - window.newestTime());
    v_ba_a = (r_ba_a - previous->r_ba_a()) / dt + 0.5 * (x.v_ba_a() - previous->v_ba_a());
  }
  x.X_ab = SE23(C_ab, v_ba_a, r_ba_a);
  return out;
}

}  // namespace obscal::detail
