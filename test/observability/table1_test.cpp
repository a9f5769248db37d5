// Table 1 (odometry + global pose, docs/derivations.md) and its GPS counterpart (D61): for every row,
// a trajectory that satisfies it; the numerical nullspace must be exactly the span of the analytic
// null vectors of all constraints the trajectory satisfies.
#include <gtest/gtest.h>

#include "nullspace_expectations.h"
#include "obscal/observability/observability_analysis.h"
#include "obscal/observability/pose_sensor_systems.h"
#include "table1_cases.h"

namespace obscal::test {
namespace {

constexpr double kDuration = 10.0;
constexpr int kSamples = 101;

class Table1Test : public ::testing::TestWithParam<std::size_t> {
 protected:
  Table1Nominal nominal_;
  Table1Case case_ = table1Cases(nominal_).at(GetParam());
};

TEST_P(Table1Test, GlobalPoseNullspaceIsSpanOfSatisfiedConstraints) {
  const auto window = case_.motion.sample(kDuration, kSamples);
  const ObservabilitySystem system = buildGlobalPoseSystem(window, nominal_.T_bc, 0.0, GlobalPoseNoise());
  const ObservabilityAnalysis analysis = analyseObservability(system, ParameterTolerances());
  std::vector<Eigen::VectorXd> expected;
  for (const NullVector& v : case_.expected) expected.push_back(v.n);
  expectNullspaceIsSpan(system, analysis, expected);
}

TEST_P(Table1Test, GlobalPositionNullspaceIsSpanOfImages) {
  const auto window = case_.motion.sample(kDuration, kSamples);
  const Eigen::Vector3d r_cb_b = nominal_.T_bc.translation();
  const ObservabilitySystem system = buildGlobalPositionSystem(window, r_cb_b, 0.0, 0.01);
  const ObservabilityAnalysis analysis = analyseObservability(system, ParameterTolerances());
  std::vector<Eigen::VectorXd> expected;
  for (const NullVector& v : case_.expected) expected.push_back(toPositionConfiguration(v.n, r_cb_b));
  expectNullspaceIsSpan(system, analysis, expected);
}

std::string caseName(const ::testing::TestParamInfo<std::size_t>& info) {
  return table1Cases(Table1Nominal()).at(info.param).name;
}

INSTANTIATE_TEST_SUITE_P(Rows, Table1Test, ::testing::Range<std::size_t>(0, table1Cases(Table1Nominal()).size()),
                         caseName);

}  // namespace
}  // namespace obscal::test
