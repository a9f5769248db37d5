// Simulated calibration data with a known truth, shared by the calibrator tests and benchmark.
#pragma once

#include <functional>

#include <cmath>

#include "obscal/calib/calibrator.h"
#include "obscal/simulation/scenario.h"

namespace obscal::test {

struct CalibrationCase {
  simulation::MotionType motion = simulation::MotionType::kGeneral;
  double duration_s = 40.0;
  SE3 T_bc = SE3(SO3::Exp(Eigen::Vector3d(0.2, -0.3, 0.35)), Eigen::Vector3d(0.12, -0.05, 0.2));
  double tau_bc_s = 0.03;
  // The odometry frame differs from the world frame: T_oa maps world to odometry.
  SE3 T_oa = SE3(SO3::Exp(Eigen::Vector3d(0.0, 0.0, 1.1)), Eigen::Vector3d(3.0, -2.0, 0.5));
  double local_rate_hz = 100.0;
  double global_rate_hz = 20.0;
  // Odometry noise: drift (a random walk of the increments, the calibrator's model) by default, or
  // white noise on every pose (drift-free odometry) when odometry_drifts is false.
  bool odometry_drifts = false;
  double local_rotation_drift_rad_per_sqrt_s = 1e-3;
  double local_position_drift_m_per_sqrt_s = 3e-3;
  double local_rotation_sigma_rad = 2e-4;
  double local_position_sigma_m = 5e-4;
  double global_rotation_sigma_rad = 2e-3;
  double global_position_sigma_m = 5e-3;
  bool position_sensor = false;
  std::uint32_t seed = 1;
};

inline simulation::SimulatedData simulateCase(const CalibrationCase& c) {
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
  s.seed = c.seed;
  return simulation::simulate(s);
}

// Options matching the simulated noise: the drift itself, or for white pose noise of sigma on both
// ends of an increment of duration 1/global_rate the random walk of the same increment variance,
// sqrt(2) sigma sqrt(global_rate) per sqrt(second) (an approximation: see docs/calibrator.md).
// The calibrator's options with the simulation's true noise levels, fixed.
inline CalibratorOptions optionsFor(const CalibrationCase& c) {
  CalibratorOptions o;
  o.global_kind = c.position_sensor ? GlobalSensorKind::kPosition : GlobalSensorKind::kPose;
  o.local_rotation_noise_rad_per_sqrt_s = c.odometry_drifts ? c.local_rotation_drift_rad_per_sqrt_s
                                                            : std::sqrt(2.0 * c.global_rate_hz) * c.local_rotation_sigma_rad;
  o.local_translation_noise_m_per_sqrt_s = c.odometry_drifts ? c.local_position_drift_m_per_sqrt_s
                                                             : std::sqrt(2.0 * c.global_rate_hz) * c.local_position_sigma_m;
  o.global_rotation_noise_rad = c.global_rotation_sigma_rad;
  o.global_translation_noise_m = c.global_position_sigma_m;
  o.estimate_noise_from_data = false;  // the true levels, as a user who knows them would fix them
  return o;
}

// Feeds both streams in time order (the order a live system sees them); `after_global(j)`, when
// given, runs after the j-th global sample (a live tool asking for estimates as it goes).
inline void feed(Calibrator& calibrator, const CalibrationCase& c, const simulation::SimulatedData& data,
                 const std::function<void(std::size_t)>& after_global = {}) {
  std::size_t i = 0, j = 0;
  const std::size_t n_global = c.position_sensor ? data.global_positions.size() : data.global_poses.size();
  while (i < data.local_poses.size() || j < n_global) {
    const Timestamp t_global = j < n_global ? (c.position_sensor ? data.global_positions[j].t_c_ns : data.global_poses[j].t_c_ns)
                                            : std::numeric_limits<Timestamp>::max();
    if (i < data.local_poses.size() && data.local_poses[i].t_ns <= t_global) {
      calibrator.addLocalPose(data.local_poses[i].t_ns, c.T_oa * data.local_poses[i].T_ab);
      ++i;
    } else if (c.position_sensor) {
      calibrator.addGlobalPosition(data.global_positions[j].t_c_ns, data.global_positions[j].r_ca_a);
      ++j;
    } else {
      calibrator.addGlobalPose(data.global_poses[j].t_c_ns, data.global_poses[j].T_ac);
      ++j;
    }
    if (after_global && j > 0 && (i >= data.local_poses.size() || data.local_poses[i].t_ns > t_global)) after_global(j);
  }
}

}  // namespace obscal::test
