// Trajectory interpolation and velocities against an analytic trajectory.
#include "obscal/core/trajectory.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "obscal/core/errors.h"

namespace obscal {
namespace {

// C(t) = Exp(a(t) e_z) Exp(b(t) e_y), r(t) = (sin t, cos 2t, t/2), with a = 0.8 sin(0.9 t), b = 0.5 t.
// Body rate: C^T C_dot = B^T (a' e_z)^x B + (b' e_y)^x  ->  omega = a' B^T e_z + b' e_y.
struct AnalyticTrajectory {
  static double a(double t) { return 0.8 * std::sin(0.9 * t); }
  static double aDot(double t) { return 0.72 * std::cos(0.9 * t); }
  static double b(double t) { return 0.5 * t; }
  static double bDot(double) { return 0.5; }

  static SE3 pose(double t) {
    const SO3 A = SO3::Exp(a(t) * Eigen::Vector3d::UnitZ());
    const SO3 B = SO3::Exp(b(t) * Eigen::Vector3d::UnitY());
    return SE3(A * B, Eigen::Vector3d(std::sin(t), std::cos(2 * t), 0.5 * t));
  }
  static Eigen::Vector3d velocityWorld(double t) { return {std::cos(t), -2 * std::sin(2 * t), 0.5}; }
  static Eigen::Vector3d rateBody(double t) {
    const SO3 B = SO3::Exp(b(t) * Eigen::Vector3d::UnitY());
    return aDot(t) * B.matrix().transpose() * Eigen::Vector3d::UnitZ() + bDot(t) * Eigen::Vector3d::UnitY();
  }
};

Trajectory sampled(double rate_hz, double duration_s) {
  std::vector<StampedPose> poses;
  const Timestamp step = fromSeconds(1.0 / rate_hz);
  for (Timestamp t = 0; t <= fromSeconds(duration_s); t += step) poses.push_back({t, AnalyticTrajectory::pose(toSeconds(t))});
  return Trajectory(std::move(poses));
}

TEST(TrajectoryTest, ReproducesKnotsExactly) {
  const Trajectory traj = sampled(50.0, 2.0);
  for (const StampedPose& p : traj.poses()) EXPECT_TRUE(traj.poseAt(p.t_ns).isApprox(p.T_ab, 1e-12));
}

TEST(TrajectoryTest, InterpolatesPoseBetweenKnots) {
  // 200 Hz sampling; slerp error ~ h^2 |omega_dot| / 8 ~ 3e-6 rad, Hermite position error ~ h^3.
  const Trajectory traj = sampled(200.0, 5.0);
  std::mt19937 rng(53);
  std::uniform_int_distribution<Timestamp> when(traj.startTime(), traj.endTime());
  for (int k = 0; k < 500; ++k) {
    const Timestamp t = when(rng);
    const SE3 expected = AnalyticTrajectory::pose(toSeconds(t));
    const SE3::Tangent error = traj.poseAt(t).minus(expected);
    EXPECT_LT(error.head<3>().norm(), 1e-5) << "t = " << t;
    EXPECT_LT(error.tail<3>().norm(), 1e-5) << "t = " << t;
  }
}

TEST(TrajectoryTest, VelocitiesMatchAnalyticDerivatives) {
  // Second-order differences at 200 Hz: errors ~ h^2 |third derivative| ~ 1e-4.
  const Trajectory traj = sampled(200.0, 5.0);
  std::mt19937 rng(59);
  std::uniform_int_distribution<Timestamp> when(traj.startTime() + fromSeconds(0.05), traj.endTime() - fromSeconds(0.05));
  for (int k = 0; k < 500; ++k) {
    const Timestamp t = when(rng);
    const double ts = toSeconds(t);
    EXPECT_LT((traj.linearVelocityWorld(t) - AnalyticTrajectory::velocityWorld(ts)).norm(), 2e-4) << "t = " << ts;
    EXPECT_LT((traj.angularVelocityBody(t) - AnalyticTrajectory::rateBody(ts)).norm(), 2e-4) << "t = " << ts;
    const Eigen::Vector3d v_body =
        AnalyticTrajectory::pose(ts).rotation().matrix().transpose() * AnalyticTrajectory::velocityWorld(ts);
    EXPECT_LT((traj.linearVelocityBody(t) - v_body).norm(), 2e-4) << "t = " << ts;
  }
}

TEST(TrajectoryTest, VelocityErrorShrinksQuadraticallyWithSampleSpacing) {
  // Worst error over [1 s, 2 s]: halving the spacing must (about) quarter it.
  const auto worstError = [](double rate) {
    const Trajectory traj = sampled(rate, 3.0);
    double worst = 0.0;
    for (Timestamp t = fromSeconds(1.0); t <= fromSeconds(2.0); t += 1'000'000) {
      const double ts = toSeconds(t);
      worst = std::max({worst, (traj.angularVelocityBody(t) - AnalyticTrajectory::rateBody(ts)).norm(),
                        (traj.linearVelocityWorld(t) - AnalyticTrajectory::velocityWorld(ts)).norm()});
    }
    return worst;
  };
  const double coarse = worstError(50.0);
  const double fine = worstError(100.0);
  EXPECT_LT(fine, 0.35 * coarse) << "coarse " << coarse << " fine " << fine;
}

TEST(TrajectoryTest, HandlesUnevenSpacing) {
  std::vector<StampedPose> poses;
  std::mt19937 rng(61);
  std::uniform_int_distribution<Timestamp> jitter(2'000'000, 8'000'000);
  for (Timestamp t = 0; t < fromSeconds(3.0); t += jitter(rng)) poses.push_back({t, AnalyticTrajectory::pose(toSeconds(t))});
  const Trajectory traj(std::move(poses));
  const Timestamp t = fromSeconds(1.5);
  EXPECT_LT((traj.linearVelocityWorld(t) - AnalyticTrajectory::velocityWorld(1.5)).norm(), 1e-3);
  EXPECT_LT((traj.angularVelocityBody(t) - AnalyticTrajectory::rateBody(1.5)).norm(), 1e-3);
}

TEST(TrajectoryTest, RejectsQueriesOutsideTheSpan) {
  const Trajectory traj = sampled(10.0, 1.0);
  EXPECT_THROW(traj.poseAt(traj.startTime() - 1), OutOfRange);
  EXPECT_THROW(traj.angularVelocityBody(traj.endTime() + 1), OutOfRange);
  EXPECT_NO_THROW(traj.poseAt(traj.endTime()));
  EXPECT_NO_THROW(traj.linearVelocityWorld(traj.startTime()));
}

TEST(TrajectoryTest, RejectsUnsortedOrTooFewPoses) {
  EXPECT_THROW(Trajectory({{0, SE3()}}), InvalidArgument);
  EXPECT_THROW(Trajectory({{0, SE3()}, {5, SE3()}, {5, SE3()}}), InvalidArgument);
  EXPECT_THROW(Trajectory({{10, SE3()}, {5, SE3()}}), InvalidArgument);
}

}  // namespace
}  // namespace obscal

namespace obscal {
namespace {

TEST(TimeArithmeticTest, FromSecondsSaturatesInsteadOfOverflowing) {
  EXPECT_EQ(fromSeconds(1.5), 1'500'000'000);
  EXPECT_GT(fromSeconds(std::numeric_limits<double>::infinity()), 9'000'000'000'000'000'000LL);
  EXPECT_LT(fromSeconds(-1e300), -9'000'000'000'000'000'000LL);
  EXPECT_EQ(fromSeconds(std::numeric_limits<double>::quiet_NaN()), 0);
  EXPECT_EQ(saturatingAdd(INT64_MAX - 1, 5), INT64_MAX);
  EXPECT_EQ(saturatingSub(INT64_MIN + 1, 5), INT64_MIN);
  EXPECT_EQ(saturatingSub(5, INT64_MIN), INT64_MAX);
  EXPECT_EQ(saturatingAdd(-3, 5), 2);
  EXPECT_TRUE(isPlausibleStamp(fromSeconds(1.7e9)));
  EXPECT_FALSE(isPlausibleStamp(fromSeconds(4.4e9)));
  EXPECT_FALSE(isPlausibleStamp(fromSeconds(-4.4e9)));
}

TEST(TrajectoryBoundsTest, StampsWhoseDifferenceWouldOverflowAreRefused) {
  // -9e9 s and +9e9 s: their difference (1.8e19 ns) does not fit in int64.
  std::vector<StampedPose> poses = {{fromSeconds(-9e9), SE3()}, {fromSeconds(9e9), SE3()}};
  try {
    Trajectory trajectory(poses);
    FAIL() << "implausible stamps accepted";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("beyond"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace obscal
