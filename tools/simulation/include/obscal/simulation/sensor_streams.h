// Sensor streams generated from a Motion: local odometry poses, global poses, global positions
// (GPS-like) and IMU samples, with known extrinsic, time offset and noise.
//
// Contract
//   Each function validates its options (throws InvalidArgument naming the field: rates > 0, noise
//   >= 0, everything finite) and returns samples in strictly increasing stamp order. Noise comes from
//   a std::mt19937 seeded with std::seed_seq{seed, stream tag}, one fixed tag per stream, so the same
//   seed gives the same samples bit for bit, and two streams with the same seed get independent noise.
//   With zero noise every sample equals the truth exactly (the same floating-point expression the
//   tests evaluate, see each function).
//
// Conventions (docs/conventions.md)
//   Body b = the odometry sensor and the IMU; sensor c = the global pose sensor or GPS antenna;
//   extrinsic T_bc = (C_bc, r_cb_b). Time offset: t_b = t_c + tau_bc for the same instant, so a sample
//   of c stamped t_c was taken at body time t_c + tau_bc.
//   Sampling: body streams at t_b = startTime() + k / rate_hz, k = 0, 1, ... while t_b <= endTime().
//   Streams of c are regular in c's own clock: t_c = startTime() + k / rate_hz for every k >= 0 whose
//   body time t_c + tau_bc lies in [startTime(), endTime()].
//   Pose noise is independent on rotation and position, as pose sensors report it and as the
//   global pose model measures it (models/global_pose.h, globalPoseError): C_noisy = Exp(dphi) C,
//   r_noisy = r + dr, with dphi, dr zero-mean Gaussian of per-axis standard deviations (rad, m),
//   resolved in a. (The split perturbation SE3::plus would also turn r by dphi, a position error that
//   grows with the distance from the origin.)
//   IMU (docs/derivations.md (D14)): gyro = omega_ba_b + b_g + n_g, accel = C_ab^T (a_ba_a - g_a) + b_a + n_a with
//   g_a = (0, 0, -kStandardGravity); Kalibr-style continuous densities, discretised at the sample
//   interval dt as sigma_white = density / sqrt(dt), sigma_bias_step = random_walk * sqrt(dt).
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "obscal/core/se3.h"
#include "obscal/core/time.h"
#include "obscal/core/trajectory.h"
#include "obscal/simulation/motion.h"

namespace obscal {
namespace simulation {

constexpr double kStandardGravity = 9.80665;  // m/s^2

// The calibration truth between body b and sensor c.
struct SensorExtrinsic {
  SE3 T_bc;
  double tau_bc_s = 0.0;  // t_b = t_c + tau_bc
};

// Per-axis standard deviations of the rotation (dphi, left) and position (dr) noise.
struct PoseNoise {
  Eigen::Vector3d rotation_rad = Eigen::Vector3d::Zero();
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
};

struct PoseStreamOptions {
  double rate_hz = 100.0;
  PoseNoise noise;  // white noise on each pose
  std::uint32_t seed = 1;
  // Odometry drift (local stream only): each increment between consecutive samples is perturbed
  // in the body frame by (dphi, dr) of standard deviation drift * sqrt(dt), and the increments are
  // chained, so the error is a random walk (per sqrt(second)), as wheel or visual odometry drifts.
  PoseNoise drift;
};

struct PositionStreamOptions {
  double rate_hz = 10.0;
  Eigen::Vector3d noise_m = Eigen::Vector3d::Zero();  // per-axis standard deviation in a
  std::uint32_t seed = 1;
};

// Kalibr's imu.yaml parameters (continuous time), plus the initial biases.
struct ImuNoise {
  double gyroscope_noise_density = 0.0;       // rad / s / sqrt(Hz)
  double gyroscope_random_walk = 0.0;         // rad / s^2 / sqrt(Hz)
  double accelerometer_noise_density = 0.0;   // m / s^2 / sqrt(Hz)
  double accelerometer_random_walk = 0.0;     // m / s^3 / sqrt(Hz)
  Eigen::Vector3d initial_gyro_bias_b = Eigen::Vector3d::Zero();
  Eigen::Vector3d initial_accel_bias_b = Eigen::Vector3d::Zero();
};

struct ImuStreamOptions {
  double rate_hz = 200.0;
  ImuNoise noise;
  std::uint32_t seed = 1;
};

// A pose of sensor c in a, stamped in c's clock.
struct GlobalPoseSample {
  Timestamp t_c_ns = 0;
  SE3 T_ac;
};

// A position of sensor c (antenna) in a, stamped in c's clock.
struct GlobalPositionSample {
  Timestamp t_c_ns = 0;
  Eigen::Vector3d r_ca_a = Eigen::Vector3d::Zero();
};

struct ImuSample {
  Timestamp t_ns = 0;                                   // body time
  Eigen::Vector3d gyro_b = Eigen::Vector3d::Zero();     // rad/s
  Eigen::Vector3d accel_b = Eigen::Vector3d::Zero();    // m/s^2, specific force
  Eigen::Vector3d gyro_bias_b = Eigen::Vector3d::Zero();   // true bias at t_ns
  Eigen::Vector3d accel_bias_b = Eigen::Vector3d::Zero();  // true bias at t_ns
};

// Sample times of a body stream (see Sampling above). Throws InvalidArgument if rate_hz <= 0.
std::vector<Timestamp> bodySampleTimes(const Motion& motion, double rate_hz);
// Sample times of a stream of c (see Sampling above). Throws InvalidArgument if rate_hz <= 0.
std::vector<Timestamp> sensorSampleTimes(const Motion& motion, double rate_hz, double tau_bc_s);

// Local odometry T_ab at body time t: noise-free value motion.stateAt(t).T_ab.
std::vector<StampedPose> simulateLocalPoses(const Motion& motion, const PoseStreamOptions& options);

// Global poses T_ac stamped t_c: noise-free value motion.stateAt(t_c, tau_bc).T_ab * T_bc.
std::vector<GlobalPoseSample> simulateGlobalPoses(const Motion& motion, const SensorExtrinsic& extrinsic,
                                                  const PoseStreamOptions& options);

// Global positions r_ca_a stamped t_c: noise-free value T_ab.act(r_cb_b) = r_ba_a + C_ab r_cb_b at
// motion.stateAt(t_c, tau_bc), with r_cb_b = extrinsic.T_bc.translation() (the lever arm; C_bc unused).
std::vector<GlobalPositionSample> simulateGlobalPositions(const Motion& motion, const SensorExtrinsic& extrinsic,
                                                          const PositionStreamOptions& options);

// IMU samples at body time (the IMU is the body frame b). The bias at sample k is
// b_k = b_0 + sum of k random-walk steps.
std::vector<ImuSample> simulateImu(const Motion& motion, const ImuStreamOptions& options);

// The core trajectory through the given poses (at least two, stamps strictly increasing; otherwise
// Trajectory's constructor throws InvalidArgument).
Trajectory toTrajectory(const std::vector<StampedPose>& poses);

}  // namespace simulation
}  // namespace obscal
