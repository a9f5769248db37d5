#include "obscal/simulation/sensor_streams.h"

#include <cmath>
#include <string>

#include "obscal/core/errors.h"
#include "random.h"

namespace obscal {
namespace simulation {
namespace {

// One generator tag per stream: the same seed gives every stream its own independent noise.
constexpr std::uint32_t kLocalPoseTag = 1;
constexpr std::uint32_t kGlobalPoseTag = 2;
constexpr std::uint32_t kGlobalPositionTag = 3;
constexpr std::uint32_t kImuTag = 4;
constexpr std::uint32_t kLocalDriftTag = 5;

void requireRate(double rate_hz, const std::string& stream) {
  if (!std::isfinite(rate_hz) || rate_hz <= 0.0) {
    throw InvalidArgument(stream + " rate_hz must be finite and > 0, got " + std::to_string(rate_hz));
  }
}

void requireSigma(const Eigen::Vector3d& sigma, const std::string& field) {
  if (!sigma.allFinite() || (sigma.array() < 0.0).any()) {
    throw InvalidArgument(field + " standard deviations must be finite and >= 0");
  }
}

void requireNonNegative(double value, const std::string& field) {
  if (!std::isfinite(value) || value < 0.0) {
    throw InvalidArgument(field + " must be finite and >= 0, got " + std::to_string(value));
  }
}

void requireFiniteOffset(double tau_bc_s) {
  if (!std::isfinite(tau_bc_s)) throw InvalidArgument("SensorExtrinsic.tau_bc_s must be finite");
}

Eigen::Vector3d gaussian(std::mt19937& rng, const Eigen::Vector3d& sigma) {
  Eigen::Vector3d n;
  for (int i = 0; i < 3; ++i) n[i] = sigma[i] * detail::standardNormal(rng);
  return n;
}

// Noise-free input is returned as it is (no draws), so a zero-noise stream is exactly the truth.
SE3 perturb(const SE3& T, const PoseNoise& noise, std::mt19937& rng) {
  if (noise.rotation_rad.isZero(0.0) && noise.position_m.isZero(0.0)) return T;
  const Eigen::Vector3d dphi = gaussian(rng, noise.rotation_rad);
  const Eigen::Vector3d dr = gaussian(rng, noise.position_m);
  return SE3(SO3::Exp(dphi) * T.rotation(), T.translation() + dr);
}

// Offset of sample k from the start: k / rate_hz rounded to the nanosecond, without accumulating error.
Timestamp sampleOffset(std::int64_t k, double rate_hz) {
  return fromSeconds(static_cast<double>(k) / rate_hz);
}

}  // namespace

std::vector<Timestamp> bodySampleTimes(const Motion& motion, double rate_hz) {
  requireRate(rate_hz, "body stream");
  std::vector<Timestamp> times;
  for (std::int64_t k = 0;; ++k) {
    const Timestamp t = motion.startTime() + sampleOffset(k, rate_hz);
    if (t > motion.endTime()) break;
    times.push_back(t);
  }
  return times;
}

std::vector<Timestamp> sensorSampleTimes(const Motion& motion, double rate_hz, double tau_bc_s) {
  requireRate(rate_hz, "sensor stream");
  requireFiniteOffset(tau_bc_s);
  const double duration_s = toSeconds(motion.endTime() - motion.startTime());
  std::vector<Timestamp> times;
  for (std::int64_t k = 0;; ++k) {
    const Timestamp offset = sampleOffset(k, rate_hz);
    const double s_body = toSeconds(offset) + tau_bc_s;  // body time of the sample, from the start
    if (s_body > duration_s) break;
    if (s_body >= 0.0) times.push_back(motion.startTime() + offset);
  }
  return times;
}

std::vector<StampedPose> simulateLocalPoses(const Motion& motion, const PoseStreamOptions& options) {
  requireSigma(options.noise.rotation_rad, "local pose rotation noise");
  requireSigma(options.noise.position_m, "local pose position noise");
  requireSigma(options.drift.rotation_rad, "local pose rotation drift");
  requireSigma(options.drift.position_m, "local pose position drift");
  std::mt19937 rng = detail::makeGenerator(options.seed, kLocalPoseTag);
  std::mt19937 drift_rng = detail::makeGenerator(options.seed, kLocalDriftTag);
  const bool drifting = !options.drift.rotation_rad.isZero(0.0) || !options.drift.position_m.isZero(0.0);
  std::vector<StampedPose> poses;
  SE3 previous_truth, drifted;  // the drifted odometry pose chains perturbed true increments
  for (const Timestamp t : bodySampleTimes(motion, options.rate_hz)) {
    const SE3 truth = motion.stateAt(t).T_ab;
    if (drifting) {
      if (poses.empty()) {
        drifted = truth;
      } else {
        const double sqrt_dt = std::sqrt(toSeconds(t - poses.back().t_ns));
        SE3::Tangent e;
        e << gaussian(drift_rng, options.drift.rotation_rad * sqrt_dt), gaussian(drift_rng, options.drift.position_m * sqrt_dt);
        drifted = drifted * (previous_truth.inverse() * truth).plus(e);
      }
      previous_truth = truth;
    }
    poses.push_back({t, perturb(drifting ? drifted : truth, options.noise, rng)});
  }
  return poses;
}

std::vector<GlobalPoseSample> simulateGlobalPoses(const Motion& motion, const SensorExtrinsic& extrinsic,
                                                  const PoseStreamOptions& options) {
  requireSigma(options.noise.rotation_rad, "global pose rotation noise");
  requireSigma(options.noise.position_m, "global pose position noise");
  std::mt19937 rng = detail::makeGenerator(options.seed, kGlobalPoseTag);
  std::vector<GlobalPoseSample> samples;
  for (const Timestamp t_c : sensorSampleTimes(motion, options.rate_hz, extrinsic.tau_bc_s)) {
    const SE3 T_ac = motion.stateAt(t_c, extrinsic.tau_bc_s).T_ab * extrinsic.T_bc;
    samples.push_back({t_c, perturb(T_ac, options.noise, rng)});
  }
  return samples;
}

std::vector<GlobalPositionSample> simulateGlobalPositions(const Motion& motion, const SensorExtrinsic& extrinsic,
                                                          const PositionStreamOptions& options) {
  requireSigma(options.noise_m, "global position noise");
  std::mt19937 rng = detail::makeGenerator(options.seed, kGlobalPositionTag);
  const bool noisy = !options.noise_m.isZero(0.0);
  std::vector<GlobalPositionSample> samples;
  for (const Timestamp t_c : sensorSampleTimes(motion, options.rate_hz, extrinsic.tau_bc_s)) {
    Eigen::Vector3d r_ca_a = motion.stateAt(t_c, extrinsic.tau_bc_s).T_ab.act(extrinsic.T_bc.translation());
    if (noisy) r_ca_a += gaussian(rng, options.noise_m);
    samples.push_back({t_c, r_ca_a});
  }
  return samples;
}

std::vector<ImuSample> simulateImu(const Motion& motion, const ImuStreamOptions& options) {
  const ImuNoise& noise = options.noise;
  requireNonNegative(noise.gyroscope_noise_density, "ImuNoise.gyroscope_noise_density");
  requireNonNegative(noise.gyroscope_random_walk, "ImuNoise.gyroscope_random_walk");
  requireNonNegative(noise.accelerometer_noise_density, "ImuNoise.accelerometer_noise_density");
  requireNonNegative(noise.accelerometer_random_walk, "ImuNoise.accelerometer_random_walk");
  if (!noise.initial_gyro_bias_b.allFinite() || !noise.initial_accel_bias_b.allFinite()) {
    throw InvalidArgument("ImuNoise initial biases must be finite");
  }
  requireRate(options.rate_hz, "IMU");
  const double dt = 1.0 / options.rate_hz;
  const Eigen::Vector3d sigma_gyro = Eigen::Vector3d::Constant(noise.gyroscope_noise_density / std::sqrt(dt));
  const Eigen::Vector3d sigma_accel = Eigen::Vector3d::Constant(noise.accelerometer_noise_density / std::sqrt(dt));
  const Eigen::Vector3d sigma_gyro_walk = Eigen::Vector3d::Constant(noise.gyroscope_random_walk * std::sqrt(dt));
  const Eigen::Vector3d sigma_accel_walk = Eigen::Vector3d::Constant(noise.accelerometer_random_walk * std::sqrt(dt));
  const Eigen::Vector3d g_a(0.0, 0.0, -kStandardGravity);

  std::mt19937 rng = detail::makeGenerator(options.seed, kImuTag);
  Eigen::Vector3d b_g = noise.initial_gyro_bias_b;
  Eigen::Vector3d b_a = noise.initial_accel_bias_b;
  std::vector<ImuSample> samples;
  for (const Timestamp t : bodySampleTimes(motion, options.rate_hz)) {
    const KinematicState state = motion.stateAt(t);
    ImuSample sample;
    sample.t_ns = t;
    sample.gyro_bias_b = b_g;
    sample.accel_bias_b = b_a;
    sample.gyro_b = state.omega_ba_b + b_g;
    sample.accel_b = state.T_ab.rotation().matrix().transpose() * (state.a_ba_a - g_a) + b_a;
    // Draw only what is non-zero, so a noise-free IMU is exactly the truth.
    if (noise.gyroscope_noise_density > 0.0) sample.gyro_b += gaussian(rng, sigma_gyro);
    if (noise.accelerometer_noise_density > 0.0) sample.accel_b += gaussian(rng, sigma_accel);
    if (noise.gyroscope_random_walk > 0.0) b_g += gaussian(rng, sigma_gyro_walk);
    if (noise.accelerometer_random_walk > 0.0) b_a += gaussian(rng, sigma_accel_walk);
    samples.push_back(sample);
  }
  return samples;
}

Trajectory toTrajectory(const std::vector<StampedPose>& poses) { return Trajectory(poses); }

}  // namespace simulation
}  // namespace obscal
