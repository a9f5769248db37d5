#include "calibration_data.h"

#include <cmath>

namespace obscal::test {

simulation::SimulatedData simulateCase(const CalibrationCase& c) {
  simulation::Scenario s;
  s.motion_type = c.motion;
  s.motion.duration_s = c.duration_s;
  s.motion.seed = c.seed;
  s.extrinsic.T_bc = c.T_bc;
  s.extrinsic.tau_bc_s = c.tau_bc_s;
  s.local_pose.rate_hz = c.local_rate_hz;
  if (c.odometry_drifts) {
    s.local_pose.drift.rotation_rad.setConstant(c.local_rotation_drift_rad_per_sqrt_s);
    s.local_pose.drift.position_m.setConstant(c.local_position_drift_m_per_sqrt_s);
  } else {
    s.local_pose.noise.rotation_rad.setConstant(c.local_rotation_sigma_rad);
    s.local_pose.noise.position_m.setConstant(c.local_position_sigma_m);
  }
  s.global_pose.rate_hz = c.global_rate_hz;
  s.global_pose.noise.rotation_rad.setConstant(c.global_rotation_sigma_rad);
  s.global_pose.noise.position_m.setConstant(c.global_position_sigma_m);
  s.global_position.rate_hz = c.global_rate_hz;
  s.global_position.noise_m.setConstant(c.global_position_sigma_m);
  s.imu.rate_hz = c.imu_rate_hz;
  s.imu.noise = c.imu_noise;
  s.seed = c.seed;
  return simulation::simulate(s);
}

CalibratorOptions optionsFor(const CalibrationCase& c) {
  CalibratorOptions o;
  o.global_kind = c.position_sensor ? GlobalSensorKind::kPosition : GlobalSensorKind::kPose;
  o.local_rotation_noise_rad_per_sqrt_s = c.odometry_drifts ? c.local_rotation_drift_rad_per_sqrt_s
                                                            : std::sqrt(2.0 * c.global_rate_hz) * c.local_rotation_sigma_rad;
  o.local_translation_noise_m_per_sqrt_s = c.odometry_drifts ? c.local_position_drift_m_per_sqrt_s
                                                             : std::sqrt(2.0 * c.global_rate_hz) * c.local_position_sigma_m;
  o.global_rotation_noise_rad = c.global_rotation_sigma_rad;
  o.global_translation_noise_m = c.global_position_sigma_m;
  o.estimate_noise_from_data = false;  // the true levels, as a user who knows them would fix them
  if (c.imu_body) {
    o.body_kind = BodySensorKind::kImu;
    if (c.sensor_odometry) o.pose_residuals = PoseResiduals::kIncrements;
    o.imu_noise = {c.imu_noise.gyroscope_noise_density, c.imu_noise.gyroscope_random_walk,
                   c.imu_noise.accelerometer_noise_density, c.imu_noise.accelerometer_random_walk};
  }
  return o;
}

MeasurementLog measurementLog(const CalibrationCase& c, const simulation::SimulatedData& data) {
  MeasurementLog log;
  log.sensor = c.position_sensor ? GlobalSensorKind::kPosition : GlobalSensorKind::kPose;
  if (c.imu_body) {
    log.body = BodySensorKind::kImu;
    log.imu.reserve(data.imu.size());
    for (const simulation::ImuSample& u : data.imu) log.imu.push_back({u.t_ns, {u.gyro_b, u.accel_b}});
  } else {
    log.local.reserve(data.local_poses.size());
    for (const StampedPose& p : data.local_poses) log.local.push_back({p.t_ns, c.T_oa * p.T_ab});
  }
  if (c.sensor_odometry) {
    const Timestamp tau = fromSeconds(c.tau_bc_s);
    for (const StampedPose& p : data.local_poses) log.global.push_back({p.t_ns - tau, c.T_oa * p.T_ab * c.T_bc, {}, {}, {}});
  } else if (c.position_sensor) {
    for (const simulation::GlobalPositionSample& g : data.global_positions) log.global.push_back({g.t_c_ns, SE3(), g.r_ca_a, {}, {}});
  } else {
    for (const simulation::GlobalPoseSample& g : data.global_poses) {
      log.global.push_back({g.t_c_ns, g.T_ac, Eigen::Vector3d::Zero(), {}, {}});
    }
  }
  return log;
}

void feed(Calibrator& calibrator, const CalibrationCase& c, const simulation::SimulatedData& data,
          const std::function<void(std::size_t)>& after_global) {
  replay(measurementLog(c, data), calibrator, [&](const ReplayProgress& progress) {
    if (after_global && progress.last_was_global) after_global(progress.global);
  });
}

}  // namespace obscal::test
