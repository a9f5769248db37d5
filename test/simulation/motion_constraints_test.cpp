// Every motion type satisfies exactly the constraints it reports (motion_type.h), checked
// numerically over the whole duration: a listed constraint holds at every sample, an unlisted one
// is violated at some sample.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "motion_test_names.h"
#include "obscal/core/errors.h"
#include "obscal/simulation/motion.h"

namespace obscal {
namespace simulation {
namespace {

constexpr double kHolds = 1e-9;     // a constraint that holds does so to rounding
constexpr double kViolated = 1e-3;  // one that does not is violated by far more somewhere

// Largest deviation from the constraint over the samples (0 when it holds exactly).
double deviation(const Motion& motion, Constraint constraint, const std::vector<KinematicState>& states) {
  const Eigen::Vector3d& k_rot = motion.rotationAxis();
  const Eigen::Vector3d& k_trans = motion.translationAxis();
  const KinematicState& first = states.front();
  double worst = 0.0;
  for (const KinematicState& x : states) {
    const Eigen::Matrix3d C = x.T_ab.rotation().matrix();
    const Eigen::Vector3d r = x.T_ab.translation();
    double d = 0.0;
    switch (constraint) {
      case Constraint::kConstantRotation:
        d = (C - first.T_ab.rotation().matrix()).norm() + x.omega_ba_b.norm();
        break;
      case Constraint::kFixedRotationAxis:
        d = (C * k_rot - k_rot).norm();
        break;
      case Constraint::kConstantAngularVelocity:
        d = (x.omega_ba_b - first.omega_ba_b).norm();
        break;
      case Constraint::kConstantBodyVelocity:
        d = (x.v_ba_b() - first.v_ba_b()).norm();
        break;
      case Constraint::kConstantWorldVelocity:
        d = (x.v_ba_a - first.v_ba_a).norm();
        break;
      case Constraint::kOneAxisTranslation:
        d = (r - k_trans.dot(r) * k_trans).norm();
        break;
      case Constraint::kPlanarTranslation:
        d = std::abs(k_rot.dot(r - first.T_ab.translation()));
        break;
      case Constraint::kNoTranslation:
        d = r.norm() + x.v_ba_a.norm() + x.a_ba_a.norm();
        break;
      case Constraint::kConstantBodyAcceleration:
        d = (x.a_ba_b() - first.a_ba_b()).norm();
        break;
      case Constraint::kConstantWorldAcceleration:
        d = (x.a_ba_a - first.a_ba_a).norm();
        break;
    }
    worst = std::max(worst, d);
  }
  return worst;
}

class MotionConstraintsTest : public testing::TestWithParam<MotionType> {};

TEST_P(MotionConstraintsTest, SatisfiesExactlyItsConstraints) {
  MotionOptions options;
  options.duration_s = 20.0;
  options.seed = 7;
  // Generic axes (not orthogonal), so that the incidental planar case does not arise.
  options.rotation_axis_a = Eigen::Vector3d(0.2, -0.3, 1.0);
  options.translation_axis_a = Eigen::Vector3d(1.0, 0.5, 0.4);
  const Motion motion = makeMotion(GetParam(), options);
  std::vector<KinematicState> states;
  for (int i = 0; i <= 400; ++i) states.push_back(motion.stateAt(motion.startTime(), 0.05 * i));

  for (const Constraint constraint : allConstraints()) {
    const double d = deviation(motion, constraint, states);
    if (motion.satisfies(constraint)) {
      EXPECT_LT(d, kHolds) << constraintName(constraint) << " is reported but violated";
    } else {
      EXPECT_GT(d, kViolated) << constraintName(constraint) << " holds but is not reported";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AllMotionTypes, MotionConstraintsTest, testing::ValuesIn(allMotionTypes()), motionTestName);

TEST(MotionConstraintsPlanarTest, OrthogonalTranslationAxisAddsPlanarTranslation) {
  MotionOptions options;  // default axes: rotation z, translation x
  const Motion motion = makeMotion(MotionType::kConstantVelocityWithoutRotation, options);
  EXPECT_TRUE(motion.satisfies(Constraint::kPlanarTranslation));
  options.translation_axis_a = Eigen::Vector3d(1.0, 0.0, 0.1);
  EXPECT_FALSE(makeMotion(MotionType::kConstantVelocityWithoutRotation, options).satisfies(Constraint::kPlanarTranslation));
}

TEST(MotionTypeTest, NamesRoundTripAndUnknownNameThrows) {
  for (const MotionType type : allMotionTypes()) EXPECT_EQ(parseMotionType(motionTypeName(type)), type);
  EXPECT_EQ(motionTypeName(MotionType::kPlanar), "planar");
  EXPECT_EQ(motionTypeName(MotionType::kOneAxisRotation), "one-axis-rotation");
  EXPECT_THROW(parseMotionType("Planar"), InvalidArgument);
}

TEST(MotionOptionsTest, InvalidOptionsThrow) {
  MotionOptions options;
  options.duration_s = 0.0;
  EXPECT_THROW(makeMotion(MotionType::kGeneral, options), InvalidArgument);
  options = MotionOptions();
  options.rotation_axis_a = Eigen::Vector3d::Zero();
  EXPECT_THROW(makeMotion(MotionType::kGeneral, options), InvalidArgument);
  options = MotionOptions();
  options.speed_m_s = std::nan("");
  EXPECT_THROW(makeMotion(MotionType::kConstantVelocityWithoutRotation, options), InvalidArgument);
}

TEST(MotionDeterminismTest, SameSeedSameMotionDifferentSeedDifferentMotion) {
  MotionOptions options;
  options.seed = 3;
  const Motion a = makeMotion(MotionType::kGeneral, options);
  const Motion b = makeMotion(MotionType::kGeneral, options);
  options.seed = 4;
  const Motion c = makeMotion(MotionType::kGeneral, options);
  const Timestamp t = a.startTime() + 5 * kNanosecondsPerSecond;
  EXPECT_EQ(a.stateAt(t).T_ab.matrix(), b.stateAt(t).T_ab.matrix());
  EXPECT_GT((a.stateAt(t).T_ab.translation() - c.stateAt(t).T_ab.translation()).norm(), 1e-3);
}

}  // namespace
}  // namespace simulation
}  // namespace obscal
