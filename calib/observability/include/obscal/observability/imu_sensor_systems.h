// Observability systems of an IMU (the body b) with a second sensor c: configurations D (global pose
// sensor), E (global position sensor) and F (local odometry), docs/derivations.md (D86)-(D88).
//
// Input: an ImuSensorWindow, the nominal IMU trajectory (states with their zero-order-hold inputs,
// stm/imu_kinematics.h) and the indices of the states at which the sensor c measures. The IMU is
// the process model and is taken as exact (no IMU noise): as for configuration C, the information
// is that of the second sensor, whitened by its noise. The measurement is taken at the nominal
// state time (dt = 0), so a nominal tau_bc is already absorbed in the measurement times; the tau
// column is the perturbation of tau_bc about it.
//
// World origin: the nominal is translated so that the first state's position is zero (a world
// translation maps an IMU trajectory to an IMU trajectory exactly); this keeps the rotation columns
// well scaled far from the origin and changes no calibration result (as D47 for A, B and C).
//
// Columns (ImuSensorColumns), all perturbations those of the measurement models and of
// calib/calibrator cost_functions.h:
//   IMU error at the window start: (dphi, dv, dr, db_gyro, db_accel), 15, ImuIndex ordering, the
//     left perturbation of imu_state.h;
//   D only: gravity tilt dtheta (2): g_a = Exp(E dtheta) g_a_nominal with E = gravityTiltAxes(g),
//     two orthonormal vectors normal to g (the world of the pose sensor is not gravity-aligned; |g|
//     is known);
//   D, F: extrinsic T_bc (dphi_c, dr_c), the split left perturbation of SE3::plus; E: the lever arm
//     r_cb_b (additive, 3);
//   tau_bc (1).
// Rows (D86-D88), with Phi_m = Phi(t_m, t_0) from imuStateTransitions and J6(Phi_m) its (phi; r)
// rows, the body pose error at t_m:
//   D: [J_y_T_ab J6(Phi_m) | J_y_T_ab [0; (t_m - t_0)^2/2 (-g^x E)] | J_y_T_bc | J_y_dt]
//      (predictGlobalPose, global_pose.h; the gravity change moves the position by T^2/2 dg);
//   E: [J_y_T_ab J6(Phi_m) | J_y_r_cb_b | J_y_dt]   (predictGlobalPosition, global_position.h);
//   F: one increment per consecutive pair (i, j) of measurement states: the odometry of c,
//      y = T_ac,i^-1 T_ac,j with T_ac = T_ab T_bc at body time t + tau_bc (relative_pose.h, its
//      split output error), chained through predictGlobalPose's Jacobians of T_ac (position
//      additive, hence S(r) = [[I, 0], [r^x, I]] to the split perturbation) at both ends.
// Noise: D GlobalPoseNoise per measurement; E the position standard deviation; F PoseIncrementNoise
// per increment (rotation rad, translation m, in relativePoseError's split form).
//
// Errors: InvalidArgument for a malformed trajectory (ImuNominalTrajectory::validate), measurement
// indices out of range or not increasing, fewer than two measurements (F: fewer than two gives no
// increment), non-finite nominal values, noise that is not finite and > 0.
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "obscal/core/se3.h"
#include "obscal/observability/motion_sample.h"
#include "obscal/observability/observability_system.h"
#include "obscal/observability/pose_sensor_systems.h"
#include "obscal/stm/imu_kinematics.h"

namespace obscal {

struct ImuSensorWindow {
  ImuNominalTrajectory imu;
  std::vector<std::size_t> measurements;  // indices into imu.states, strictly increasing
};

// Standard deviations of one odometry increment, in relativePoseError's split form.
struct PoseIncrementNoise {
  double rotation_rad = 0.01;
  double translation_m = 0.01;
};

// Column offsets of D, E and F.
struct ImuSensorColumns {
  static constexpr int kImu = 0;
  // D
  static constexpr int kPoseGravityTilt = 15;
  static constexpr int kPoseExtrinsicRotation = 17;
  static constexpr int kPoseExtrinsicTranslation = 20;
  static constexpr int kPoseTimeOffset = 23;
  static constexpr int kPoseCount = 24;
  // E
  static constexpr int kPositionLeverArm = 15;
  static constexpr int kPositionTimeOffset = 18;
  static constexpr int kPositionCount = 19;
  // F
  static constexpr int kOdometryExtrinsicRotation = 15;
  static constexpr int kOdometryExtrinsicTranslation = 18;
  static constexpr int kOdometryTimeOffset = 21;
  static constexpr int kOdometryCount = 22;
};

// The tilt axes of gravity (3x2) as the calibrator's gravity tilt block defines them
// (gravityTiltBasis of calib/calibrator's IMU costs): with n = g/|g| and e_k the world axis least
// aligned with n, e1 = unit(n x e_k), e2 = n x e1. So the gravity-tilt columns of D are the
// calibrator's tilt delta at delta = 0. Throws InvalidArgument for a zero or non-finite g.
Eigen::Matrix<double, 3, 2> gravityTiltAxes(const Eigen::Vector3d& g_a);

// Configuration D: IMU + global pose sensor in a world that is not gravity-aligned.
ObservabilitySystem buildImuPoseSystem(const ImuSensorWindow& window, const SE3& T_bc, const GlobalPoseNoise& noise);
// Configuration E: IMU + global position sensor, gravity known (ENU world).
ObservabilitySystem buildImuPositionSystem(const ImuSensorWindow& window, const Eigen::Vector3d& r_cb_b,
                                           double position_sigma_m);
// Configuration F: IMU + local odometry of c (a pose stream in its own world, increments only).
ObservabilitySystem buildImuOdometrySystem(const ImuSensorWindow& window, const SE3& T_bc,
                                           const PoseIncrementNoise& noise);

// The window translated so that its first state is at the world origin (what the builders use).
ImuSensorWindow atWindowOrigin(const ImuSensorWindow& window);

// An IMU window from a pose window, ASSUMING the IMU trajectory is the given poses (imuTrajectoryFromPoses,
// vins_system.h: zero biases, zero-order-hold inputs reproducing C and v) and that the sensor measures
// at every pose.
ImuSensorWindow imuSensorWindowFromPoses(const std::vector<MotionSample>& window);

// The nominal states at the measurements as MotionSamples (for classifyMotion).
std::vector<MotionSample> measurementsAsMotion(const ImuSensorWindow& window);

}  // namespace obscal
