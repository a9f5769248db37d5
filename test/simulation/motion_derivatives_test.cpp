// The analytic derivatives of every motion are exact: central differences of the pose give the
// body angular velocity and the world velocity, and differences of those give the accelerations.
#include <gtest/gtest.h>

#include "motion_test_names.h"
#include "obscal/simulation/motion.h"

namespace obscal {
namespace simulation {
namespace {

// Central differences with step h have error O(h^2) (~1e-8 for these smooth, slow motions); a wrong
// analytic derivative is off by O(1).
constexpr double kStep = 1e-4;
constexpr double kTolerance = 1e-6;

class MotionDerivativesTest : public testing::TestWithParam<MotionType> {};

TEST_P(MotionDerivativesTest, AnalyticDerivativesMatchCentralDifferences) {
  MotionOptions options;
  options.seed = 11;
  options.rotation_axis_a = Eigen::Vector3d(0.3, 0.1, 1.0);
  options.translation_axis_a = Eigen::Vector3d(1.0, -0.4, 0.2);
  const Motion motion = makeMotion(GetParam(), options);
  for (const double s : {0.0, 3.7, 12.25, 29.0}) {
    const KinematicState x = motion.stateAt(motion.startTime(), s);
    const KinematicState before = motion.stateAt(motion.startTime(), s - kStep);
    const KinematicState after = motion.stateAt(motion.startTime(), s + kStep);

    // dC/dt = C omega^x  =>  Log(C(t-h)^T C(t+h)) / 2h -> omega.
    const Eigen::Vector3d omega_fd =
        (before.T_ab.rotation().inverse() * after.T_ab.rotation()).Log() / (2.0 * kStep);
    EXPECT_LT((omega_fd - x.omega_ba_b).norm(), kTolerance) << "omega at s = " << s;
    const Eigen::Vector3d alpha_fd = (after.omega_ba_b - before.omega_ba_b) / (2.0 * kStep);
    EXPECT_LT((alpha_fd - x.alpha_ba_b).norm(), kTolerance) << "alpha at s = " << s;
    const Eigen::Vector3d v_fd = (after.T_ab.translation() - before.T_ab.translation()) / (2.0 * kStep);
    EXPECT_LT((v_fd - x.v_ba_a).norm(), kTolerance) << "v at s = " << s;
    const Eigen::Vector3d a_fd = (after.v_ba_a - before.v_ba_a) / (2.0 * kStep);
    EXPECT_LT((a_fd - x.a_ba_a).norm(), kTolerance) << "a at s = " << s;
  }
}

INSTANTIATE_TEST_SUITE_P(AllMotionTypes, MotionDerivativesTest, testing::ValuesIn(allMotionTypes()), motionTestName);

TEST(MotionMovesTest, GeneralMotionRotatesAboutChangingAxesAndChangesSpeed) {
  const Motion motion = makeMotion(MotionType::kGeneral, MotionOptions());
  const KinematicState x0 = motion.stateAt(motion.startTime(), 1.0);
  const KinematicState x1 = motion.stateAt(motion.startTime(), 9.0);
  EXPECT_LT(x0.omega_ba_b.normalized().dot(x1.omega_ba_b.normalized()), 0.99);
  EXPECT_GT(std::abs(x0.v_ba_a.norm() - x1.v_ba_a.norm()), 1e-2);
}

}  // namespace
}  // namespace simulation
}  // namespace obscal
