// Sensor streams agree with the motion they come from: noise-free samples equal the truth exactly,
// IMU samples integrate back to the trajectory, noise has the documented statistics, and the same
// seed reproduces every sample.
#include <cmath>

#include <gtest/gtest.h>

#include "obscal/core/errors.h"
#include "obscal/simulation/scenario.h"
#include "obscal/simulation/sensor_streams.h"

namespace obscal {
namespace simulation {
namespace {

SensorExtrinsic testExtrinsic(double tau_bc_s) {
  return {SE3(SO3::Exp(Eigen::Vector3d(0.3, -0.2, 0.9)), Eigen::Vector3d(0.2, -0.1, 0.35)), tau_bc_s};
}

Motion testMotion(double duration_s = 10.0) {
  MotionOptions options;
  options.duration_s = duration_s;
  options.seed = 5;
  return makeMotion(MotionType::kGeneral, options);
}

TEST(SensorStreamsTest, NoiseFreeGlobalPoseIsBodyPoseAtShiftedTimeTimesExtrinsic) {
  const Motion motion = testMotion();
  for (const double tau : {0.0123456789, -0.25}) {
    const SensorExtrinsic extrinsic = testExtrinsic(tau);
    const std::vector<GlobalPoseSample> samples = simulateGlobalPoses(motion, extrinsic, PoseStreamOptions{20.0, {}, 1, {}});
    ASSERT_GT(samples.size(), 150U);
    for (const GlobalPoseSample& y : samples) {
      EXPECT_EQ(y.T_ac.matrix(), (motion.stateAt(y.t_c_ns, tau).T_ab * extrinsic.T_bc).matrix());
      // Taken at body time t_c + tau inside the motion's span.
      const double s_body = toSeconds(y.t_c_ns - motion.startTime()) + tau;
      EXPECT_GE(s_body, 0.0);
      EXPECT_LE(s_body, 10.0);
    }
    EXPECT_EQ(samples[1].t_c_ns - samples[0].t_c_ns, 50'000'000);
  }
}

TEST(SensorStreamsTest, NoiseFreeGlobalPositionIsBodyPositionPlusLeverArm) {
  const Motion motion = testMotion();
  const SensorExtrinsic extrinsic = testExtrinsic(0.04);
  for (const GlobalPositionSample& y : simulateGlobalPositions(motion, extrinsic, PositionStreamOptions{10.0, Eigen::Vector3d::Zero(), 1})) {
    const SE3 T_ab = motion.stateAt(y.t_c_ns, 0.04).T_ab;
    const Eigen::Vector3d expected =
        T_ab.translation() + T_ab.rotation().matrix() * extrinsic.T_bc.translation();
    EXPECT_LT((y.r_ca_a - expected).norm(), 1e-12);
  }
}

TEST(SensorStreamsTest, NoiseFreeLocalPosesAreTheTrajectoryAndBuildACoreTrajectory) {
  const Motion motion = testMotion();
  const std::vector<StampedPose> poses = simulateLocalPoses(motion, PoseStreamOptions{50.0, {}, 1, {}});
  ASSERT_EQ(poses.size(), 501U);
  EXPECT_EQ(poses.front().t_ns, motion.startTime());
  EXPECT_EQ(poses.back().t_ns, motion.endTime());
  for (const StampedPose& p : poses) EXPECT_EQ(p.T_ab.matrix(), motion.stateAt(p.t_ns).T_ab.matrix());
  const Trajectory trajectory = toTrajectory(poses);
  const Timestamp t = poses[100].t_ns;
  EXPECT_TRUE(trajectory.poseAt(t).isApprox(poses[100].T_ab, 1e-12));
  EXPECT_LT((trajectory.linearVelocityWorld(t) - motion.stateAt(t).v_ba_a).norm(), 1e-2);
}

// Integrating noise-free IMU samples with the trapezoidal rule from the true initial state stays
// on the trajectory; a wrong gravity sign, frame or rate would drift by metres within seconds.
TEST(SensorStreamsTest, ImuSamplesIntegrateBackToTheTrajectory) {
  const Motion motion = testMotion(10.0);
  ImuStreamOptions options;
  options.rate_hz = 1000.0;
  options.noise.initial_gyro_bias_b = Eigen::Vector3d(0.01, -0.02, 0.005);
  options.noise.initial_accel_bias_b = Eigen::Vector3d(-0.1, 0.05, 0.2);
  const std::vector<ImuSample> imu = simulateImu(motion, options);
  const Eigen::Vector3d g_a(0.0, 0.0, -kStandardGravity);
  const double dt = 1e-3;

  KinematicState start = motion.stateAt(imu.front().t_ns);
  SO3 C = start.T_ab.rotation();
  Eigen::Vector3d v = start.v_ba_a, r = start.T_ab.translation();
  for (std::size_t k = 0; k + 1 < imu.size(); ++k) {
    const Eigen::Vector3d omega0 = imu[k].gyro_b - imu[k].gyro_bias_b;
    const Eigen::Vector3d omega1 = imu[k + 1].gyro_b - imu[k + 1].gyro_bias_b;
    const Eigen::Vector3d a0 = C.matrix() * (imu[k].accel_b - imu[k].accel_bias_b) + g_a;
    const SO3 C_next = C * SO3::Exp(0.5 * (omega0 + omega1) * dt);
    const Eigen::Vector3d a1 = C_next.matrix() * (imu[k + 1].accel_b - imu[k + 1].accel_bias_b) + g_a;
    r += v * dt + (2.0 * a0 + a1) * dt * dt / 6.0;
    v += 0.5 * (a0 + a1) * dt;
    C = C_next;
  }
  const KinematicState end = motion.stateAt(imu.back().t_ns);
  EXPECT_LT(C.minus(end.T_ab.rotation()).norm(), 1e-5);
  EXPECT_LT((v - end.v_ba_a).norm(), 1e-3);
  EXPECT_LT((r - end.T_ab.translation()).norm(), 1e-3);
}

TEST(SensorStreamsTest, ImuWhiteNoiseHasTheDiscretisedDensity) {
  const Motion motion = testMotion(20.0);
  ImuStreamOptions options;
  options.rate_hz = 400.0;
  options.noise.gyroscope_noise_density = 1.6968e-04;
  options.noise.accelerometer_noise_density = 2.0e-3;
  options.seed = 9;
  const std::vector<ImuSample> imu = simulateImu(motion, options);
  double gyro_sq = 0.0, accel_sq = 0.0;
  const Eigen::Vector3d g_a(0.0, 0.0, -kStandardGravity);
  for (const ImuSample& sample : imu) {
    const KinematicState x = motion.stateAt(sample.t_ns);
    gyro_sq += (sample.gyro_b - x.omega_ba_b).squaredNorm();
    accel_sq += (sample.accel_b - x.T_ab.rotation().matrix().transpose() * (x.a_ba_a - g_a)).squaredNorm();
  }
  const double n = 3.0 * static_cast<double>(imu.size());
  const double sqrt_dt = std::sqrt(1.0 / 400.0);
  EXPECT_NEAR(std::sqrt(gyro_sq / n), 1.6968e-04 / sqrt_dt, 0.03 * 1.6968e-04 / sqrt_dt);
  EXPECT_NEAR(std::sqrt(accel_sq / n), 2.0e-3 / sqrt_dt, 0.03 * 2.0e-3 / sqrt_dt);
}

TEST(SensorStreamsTest, OdometryDriftIsARandomWalkOfTheIncrements) {
  // Each increment carries the drift sigma * sqrt(dt), and the errors accumulate.
  const Motion motion = testMotion(200.0);
  PoseStreamOptions options;
  options.rate_hz = 50.0;
  options.drift.rotation_rad = Eigen::Vector3d(1e-3, 2e-3, 3e-3);
  options.drift.position_m = Eigen::Vector3d(4e-3, 5e-3, 6e-3);
  const std::vector<StampedPose> poses = simulateLocalPoses(motion, options);
  Eigen::Matrix<double, 6, 1> sum_sq = Eigen::Matrix<double, 6, 1>::Zero();
  std::size_t n = 0;
  for (std::size_t k = 1; k < poses.size(); ++k, ++n) {
    const SE3 measured = poses[k - 1].T_ab.inverse() * poses[k].T_ab;
    const SE3 truth = motion.stateAt(poses[k - 1].t_ns).T_ab.inverse() * motion.stateAt(poses[k].t_ns).T_ab;
    sum_sq += measured.minus(truth).cwiseAbs2();
  }
  const Eigen::Matrix<double, 6, 1> sigma = (sum_sq / static_cast<double>(n)).cwiseSqrt();
  Eigen::Matrix<double, 6, 1> expected;
  expected << options.drift.rotation_rad, options.drift.position_m;
  expected *= std::sqrt(1.0 / options.rate_hz);
  // 10000 increments: the sample sigma is within 3 % (~4 standard errors).
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(sigma[i], expected[i], 0.03 * expected[i]) << "axis " << i;
  // And the error accumulates: after 100 s the drift is far above one increment's.
  EXPECT_GT(poses.back().T_ab.minus(motion.stateAt(poses.back().t_ns).T_ab).norm(), 3.0 * expected.norm());
}

TEST(SensorStreamsTest, PoseNoiseHasThePerAxisStandardDeviations) {
  const Motion motion = testMotion(20.0);
  PoseStreamOptions options{200.0, {Eigen::Vector3d(0.01, 0.02, 0.0), Eigen::Vector3d(0.0, 0.05, 0.1)}, 2, {}};
  const std::vector<StampedPose> poses = simulateLocalPoses(motion, options);
  Eigen::Matrix<double, 6, 1> sum_sq = Eigen::Matrix<double, 6, 1>::Zero();
  for (const StampedPose& p : poses) {
    const SE3 truth = motion.stateAt(p.t_ns).T_ab;
    Eigen::Matrix<double, 6, 1> error;
    error << p.T_ab.rotation().minus(truth.rotation()), p.T_ab.translation() - truth.translation();
    sum_sq += error.cwiseAbs2();
  }
  const Eigen::Matrix<double, 6, 1> sigma = (sum_sq / static_cast<double>(poses.size())).cwiseSqrt();
  const Eigen::Matrix<double, 6, 1> expected = (Eigen::Matrix<double, 6, 1>() << 0.01, 0.02, 0.0, 0.0, 0.05, 0.1).finished();
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(sigma[i], expected[i], 0.05 * expected[i] + 1e-12) << "axis " << i;
}

TEST(SensorStreamsTest, SameSeedSameSamplesDifferentSeedDifferentNoise) {
  Scenario scenario;
  scenario.motion.duration_s = 3.0;
  scenario.local_pose.noise.position_m = Eigen::Vector3d::Constant(0.01);
  scenario.global_pose.noise.rotation_rad = Eigen::Vector3d::Constant(0.01);
  scenario.global_position.noise_m = Eigen::Vector3d::Constant(0.02);
  scenario.imu.noise.gyroscope_noise_density = 1e-3;
  scenario.seed = 21;
  const SimulatedData a = simulate(scenario), b = simulate(scenario);
  scenario.seed = 22;
  const SimulatedData c = simulate(scenario);
  ASSERT_EQ(a.local_poses.size(), c.local_poses.size());
  for (std::size_t i = 0; i < a.local_poses.size(); ++i) {
    EXPECT_EQ(a.local_poses[i].T_ab.matrix(), b.local_poses[i].T_ab.matrix());
  }
  EXPECT_EQ(a.global_poses.back().T_ac.matrix(), b.global_poses.back().T_ac.matrix());
  EXPECT_EQ(a.global_positions.back().r_ca_a, b.global_positions.back().r_ca_a);
  EXPECT_EQ(a.imu.back().gyro_b, b.imu.back().gyro_b);
  EXPECT_NE(a.global_positions.back().r_ca_a, c.global_positions.back().r_ca_a);
  EXPECT_NE(a.imu.back().gyro_b, c.imu.back().gyro_b);
}

TEST(SensorStreamsTest, InvalidStreamOptionsThrow) {
  const Motion motion = testMotion(1.0);
  EXPECT_THROW(simulateLocalPoses(motion, PoseStreamOptions{0.0, {}, 1, {}}), InvalidArgument);
  PoseStreamOptions negative{10.0, {Eigen::Vector3d(-1.0, 0.0, 0.0), Eigen::Vector3d::Zero()}, 1, {}};
  EXPECT_THROW(simulateLocalPoses(motion, negative), InvalidArgument);
  ImuStreamOptions imu;
  imu.noise.accelerometer_noise_density = -1.0;
  EXPECT_THROW(simulateImu(motion, imu), InvalidArgument);
  EXPECT_THROW(simulateGlobalPoses(motion, testExtrinsic(std::nan("")), PoseStreamOptions()), InvalidArgument);
}

}  // namespace
}  // namespace simulation
}  // namespace obscal
