// Simulated calibration data with a known truth, shared by the calibrator tests and benchmark
// (library obscal_test_support, test/support/CMakeLists.txt).
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>

#include "obscal/calib/calibrator.h"
#include "obscal/calib/measurement_log.h"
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
  // The body is an IMU (the simulator's, at imu_rate_hz with these Kalibr densities and initial
  // biases) instead of the odometry.
  bool imu_body = false;
  // With imu_body: the sensor is an odometry (IMU configuration F) instead of a global pose sensor.
  // Its poses are the drifting odometry of the case (odometry_drifts, at local_rate_hz) carried to
  // the sensor, T_oa T_ab T_bc, stamped in the sensor's clock; T_oa need not be gravity-aligned.
  bool sensor_odometry = false;
  double imu_rate_hz = 200.0;
  simulation::ImuNoise imu_noise{1.7e-4, 1.9e-5, 2.0e-3, 3.0e-3, Eigen::Vector3d(0.003, -0.002, 0.001),
                                 Eigen::Vector3d(0.05, -0.03, 0.08)};
  std::uint32_t seed = 1;
};

// The case's motion, streams and noise, simulated (simulation::simulate).
simulation::SimulatedData simulateCase(const CalibrationCase& c);

// Options matching the simulated noise: the drift itself, or for white pose noise of sigma on both
// ends of an increment of duration 1/global_rate the random walk of the same increment variance,
// sqrt(2) sigma sqrt(global_rate) per sqrt(second) (an approximation: see docs/calibrator.md).
// The calibrator's options with the simulation's true noise levels, fixed.
CalibratorOptions optionsFor(const CalibrationCase& c);

// The streams a calibrator receives from the case: the odometry in its own frame (T_oa * T_ab) or,
// with c.imu_body, the IMU samples, and
// the global poses or, with c.position_sensor, positions, without covariances.
MeasurementLog measurementLog(const CalibrationCase& c, const simulation::SimulatedData& data);

// Feeds both streams in time order (obscal::replay, the order a live system sees them);
// `after_global(j)`, when given, runs after the j-th global sample (a live tool asking for
// estimates as it goes).
void feed(Calibrator& calibrator, const CalibrationCase& c, const simulation::SimulatedData& data,
          const std::function<void(std::size_t)>& after_global = {});

}  // namespace obscal::test
