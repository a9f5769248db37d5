// Motion classification against Table 1 and the library's own analytic null directions: for every
// Table 1 trajectory the classifier finds exactly the classes it is in, and the null directions it
// derives from them lie in the numerical nullspace and explain all of it.
#include <gtest/gtest.h>

#include "obscal/observability/motion_classes.h"
#include "obscal/observability/null_directions.h"
#include "obscal/observability/observability_analysis.h"
#include "obscal/observability/pose_sensor_systems.h"
#include "table1_cases.h"

namespace obscal::test {
namespace {

std::string names(const std::vector<MotionClass>& classes) {
  std::string out;
  for (MotionClass c : classes) out += motionClassName(c) + " ";
  return out;
}

class MotionClassesTest : public ::testing::TestWithParam<std::size_t> {
 protected:
  Table1Nominal nominal_;
  Table1Case case_ = table1Cases(nominal_).at(GetParam());
  std::vector<MotionSample> window_ = case_.motion.sample(10.0, 101);
};

TEST_P(MotionClassesTest, FindsEveryClassTheTrajectoryIsIn) {
  const MotionClassification classification = classifyMotion(window_);
  EXPECT_EQ(names(classification.classes), names(case_.classes));
}

TEST_P(MotionClassesTest, GlobalPoseNullDirectionsExplainTheNullspace) {
  const ObservabilitySystem system = buildGlobalPoseSystem(window_, nominal_.T_bc, 0.0, GlobalPoseNoise());
  const ObservabilityAnalysis analysis = analyseObservability(system, ParameterTolerances());
  std::vector<NullDirection> directions = globalPoseNullDirections(window_, classifyMotion(window_));
  EXPECT_EQ(matchNullDirections(analysis, &directions), 0);
  for (const NullDirection& d : directions) EXPECT_TRUE(d.in_nullspace) << motionClassName(d.cause) << ", kind " << static_cast<int>(d.kind);
}

TEST_P(MotionClassesTest, GlobalPositionNullDirectionsExplainTheNullspace) {
  const Eigen::Vector3d r_cb_b = nominal_.T_bc.translation();
  const ObservabilitySystem system = buildGlobalPositionSystem(window_, r_cb_b, 0.0, 0.01);
  const ObservabilityAnalysis analysis = analyseObservability(system, ParameterTolerances());
  std::vector<NullDirection> directions = globalPositionNullDirections(window_, classifyMotion(window_), r_cb_b);
  EXPECT_EQ(matchNullDirections(analysis, &directions), 0);
  for (const NullDirection& d : directions) EXPECT_TRUE(d.in_nullspace) << motionClassName(d.cause) << ", kind " << static_cast<int>(d.kind);
}

INSTANTIATE_TEST_SUITE_P(Rows, MotionClassesTest,
                         ::testing::Range<std::size_t>(0, table1Cases(Table1Nominal()).size()),
                         [](const ::testing::TestParamInfo<std::size_t>& param) {
                           return table1Cases(Table1Nominal()).at(param.param).name;
                         });

// Tolerances are physical: a 0.2 deg wobble about a second axis still counts as one-axis rotation
// at the default 0.5 deg, and no longer at 0.1 deg.
TEST(MotionClassesToleranceTest, WobbleBelowToleranceIsOneAxisRotation) {
  Table1Nominal nominal;
  AnalyticMotion motion{oneAxisRotation(nominal.C0, nominal.k_b, 0.3, 0.4), wavyTranslation(nominal.r0)};
  const auto base = motion.rotation;
  const Eigen::Vector3d second = nominal.k_b.unitOrthogonal();
  const double wobble = 0.2 * 3.14159265358979323846 / 180.0;
  motion.rotation = [base, second, wobble](double t) {
    RotationState s = base(t);
    s.C_ab = s.C_ab * SO3::Exp(wobble * std::sin(t) * second);
    s.omega_ba_b = SO3::Exp(-wobble * std::sin(t) * second).matrix() * s.omega_ba_b + wobble * std::cos(t) * second;
    return s;
  };
  const auto window = motion.sample(10.0, 101);
  EXPECT_TRUE(classifyMotion(window).has(MotionClass::kOneAxisRotation));
  MotionTolerances strict;
  strict.rotation_rad = 0.1 * 3.14159265358979323846 / 180.0;
  EXPECT_FALSE(classifyMotion(window, strict).has(MotionClass::kOneAxisRotation));
}

}  // namespace
}  // namespace obscal::test
