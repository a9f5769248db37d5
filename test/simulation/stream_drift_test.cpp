// The drift of simulated streams (stream_drift.h): zero rates leave a stream untouched, the world
// alignment wanders with the variance of its random walk, and the odometry's increments are scaled
// by the scale at their start.
#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "obscal/core/errors.h"
#include "obscal/simulation/stream_drift.h"

namespace obscal {
namespace simulation {
namespace {

std::vector<GlobalPoseSample> staticGlobalPoses(int n, double rate_hz) {
  std::vector<GlobalPoseSample> samples;
  for (int k = 0; k < n; ++k) {
    samples.push_back({fromSeconds(k / rate_hz), SE3(SO3::Exp(Eigen::Vector3d(0.1, 0.2, 0.3)), Eigen::Vector3d(1, 2, 3))});
  }
  return samples;
}

TEST(StreamDriftTest, ZeroRatesReturnTheStreamsUnchanged) {
  const std::vector<GlobalPoseSample> global = staticGlobalPoses(50, 20.0);
  const std::vector<GlobalPoseSample> same = applyWorldAlignmentDrift(global, {});
  ASSERT_EQ(same.size(), global.size());
  for (std::size_t k = 0; k < global.size(); ++k) EXPECT_TRUE(same[k].T_ac.isApprox(global[k].T_ac, 0.0));
  std::vector<StampedPose> local;
  for (const GlobalPoseSample& g : global) local.push_back({g.t_c_ns, g.T_ac});
  const std::vector<StampedPose> unscaled = applyOdometryScaleDrift(local, 0.0);
  for (std::size_t k = 0; k < local.size(); ++k) EXPECT_TRUE(unscaled[k].T_ab.isApprox(local[k].T_ab, 0.0));
}

// After T seconds each axis of the alignment has variance q^2 T: checked over 4000 drifted streams
// (the sample variance of 12000 axis values is within 5 % of the truth: 3.9 sigma).
TEST(StreamDriftTest, WorldAlignmentWandersAsItsRandomWalk) {
  const double rate_hz = 20.0, duration_s = 30.0;
  const std::vector<GlobalPoseSample> global = staticGlobalPoses(static_cast<int>(duration_s * rate_hz) + 1, rate_hz);
  const WorldAlignmentDrift rates{1e-3, 3e-3, 0};
  double rotation_sq = 0.0, position_sq = 0.0;
  constexpr int kStreams = 4000;
  for (int s = 0; s < kStreams; ++s) {
    WorldAlignmentDrift drift = rates;
    drift.seed = static_cast<std::uint32_t>(s + 1);
    std::vector<SE3> W;
    const std::vector<GlobalPoseSample> drifted = applyWorldAlignmentDrift(global, drift, &W);
    ASSERT_EQ(W.size(), global.size());
    EXPECT_TRUE(W.front().isApprox(SE3(), 0.0));
    EXPECT_TRUE(drifted.back().T_ac.isApprox(W.back() * global.back().T_ac, 1e-12));
    rotation_sq += W.back().rotation().Log().squaredNorm();
    position_sq += W.back().translation().squaredNorm();
  }
  const double T = toSeconds(global.back().t_c_ns - global.front().t_c_ns);
  EXPECT_NEAR(rotation_sq / (3 * kStreams), rates.rotation_rad_per_sqrt_s * rates.rotation_rad_per_sqrt_s * T,
              0.05 * rates.rotation_rad_per_sqrt_s * rates.rotation_rad_per_sqrt_s * T);
  EXPECT_NEAR(position_sq / (3 * kStreams), rates.position_m_per_sqrt_s * rates.position_m_per_sqrt_s * T,
              0.05 * rates.position_m_per_sqrt_s * rates.position_m_per_sqrt_s * T);
}

// A constant velocity v along x: with s(t) = 1 + kappa t the drifted position is the sum of
// s(t_i) v dt, i.e. v t + kappa v dt^2 k(k-1)/2 at sample k; rotations are kept.
TEST(StreamDriftTest, OdometryScaleDriftScalesEachIncrementByTheScaleAtItsStart) {
  const double dt = 0.01, v = 2.0, kappa = 0.01 / 60.0;
  std::vector<StampedPose> poses;
  for (int k = 0; k <= 6000; ++k) {
    poses.push_back({fromSeconds(100.0 + k * dt), SE3(SO3::Exp(Eigen::Vector3d(0, 0, 1e-4 * k)), Eigen::Vector3d(5.0 + v * k * dt, 1, 0))});
  }
  const std::vector<StampedPose> drifted = applyOdometryScaleDrift(poses, kappa);
  for (int k : {0, 1, 100, 6000}) {
    const double expected = 5.0 + v * k * dt + kappa * v * dt * dt * k * (k - 1) / 2.0;
    EXPECT_NEAR(drifted[k].T_ab.translation().x(), expected, 1e-9) << "sample " << k;
    EXPECT_TRUE(drifted[k].T_ab.rotation().isApprox(poses[k].T_ab.rotation(), 0.0));
  }
  // After a minute the odometry has travelled 1 % / 2 further than the truth (the mean scale).
  EXPECT_NEAR((drifted.back().T_ab.translation().x() - 5.0) / (poses.back().T_ab.translation().x() - 5.0), 1.005, 1e-4);
}

TEST(StreamDriftTest, InvalidArgumentsAreRefusedNamingTheField) {
  const std::vector<GlobalPoseSample> global = staticGlobalPoses(5, 20.0);
  EXPECT_THROW(applyWorldAlignmentDrift(global, {-1.0, 0.0, 1}), InvalidArgument);
  EXPECT_THROW(applyWorldAlignmentDrift(global, {0.0, std::nan(""), 1}), InvalidArgument);
  std::vector<GlobalPoseSample> repeated = global;
  repeated[3].t_c_ns = repeated[2].t_c_ns;
  EXPECT_THROW(applyWorldAlignmentDrift(repeated, {1e-3, 0.0, 1}), InvalidArgument);
  std::vector<StampedPose> local = {{0, SE3()}, {10, SE3()}};
  EXPECT_THROW(applyOdometryScaleDrift(local, std::numeric_limits<double>::infinity()), InvalidArgument);
}

}  // namespace
}  // namespace simulation
}  // namespace obscal
