// The observability gate (calib/calibration_gate.h) on information matrices and analytic null
// directions whose verdicts are known by construction.
#include "obscal/calib/calibration_gate.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "obscal/core/errors.h"

namespace obscal {
namespace {

constexpr CalibrationBlock kRot = CalibrationBlock::kExtrinsicRotation;
constexpr CalibrationBlock kTrans = CalibrationBlock::kExtrinsicTranslation;
constexpr CalibrationBlock kTime = CalibrationBlock::kTimeOffset;
constexpr NullDirectionKind kAlongAxis = NullDirectionKind::kPositionAlongRotationAxis;  // D51
constexpr NullDirectionKind kAlongTwist = NullDirectionKind::kTimeOffsetAlongBodyTwist;   // D52
constexpr int kBodyColumns = 6;  // the observability systems' body pose columns before the calibration

const ParameterTolerances kTolerances;  // 0.5 deg, 2 cm, 2 ms

// Calibration tangent of the sensor kind: (dphi, dr, dtau) or (dr, dtau).
int dimension(GlobalSensorKind kind) { return kind == GlobalSensorKind::kPose ? 7 : 4; }

Eigen::VectorXd tolerancesOf(GlobalSensorKind kind) {
  Eigen::VectorXd t(dimension(kind));
  if (kind == GlobalSensorKind::kPose) {
    t << Eigen::Vector3d::Constant(kTolerances.rotation_rad), Eigen::Vector3d::Constant(kTolerances.translation_m),
        kTolerances.time_s;
  } else {
    t << Eigen::Vector3d::Constant(kTolerances.translation_m), kTolerances.time_s;
  }
  return t;
}

// An analytic null direction with the given calibration part (physical units).
NullDirection analytic(MotionClass cause, NullDirectionKind kind, const Eigen::VectorXd& calibration) {
  NullDirection d;
  d.cause = cause;
  d.kind = kind;
  d.vector = Eigen::VectorXd::Zero(kBodyColumns + calibration.size());
  d.vector.tail(calibration.size()) = calibration;
  d.vector(0) = 0.3;  // a body component, which the gate ignores
  return d;
}

struct ExpectedBlock {
  CalibrationBlock block;
  int offset;
  Verdict verdict;
  std::vector<Eigen::VectorXd> unobservable;  // expected directions (canonical sign)
  std::vector<int> infinite_axes;
  std::optional<int> weak_axis;               // the worst weak axis
  std::vector<NullDirectionKind> causes;      // kinds of the causing analytic directions
};

struct GateCase {
  const char* name;
  GlobalSensorKind kind;
  // Posterior standard deviations per calibration axis in tolerances (a diagonal information
  // matrix); 0 makes the axis numerically null.
  std::vector<double> sigma_in_tolerances;
  std::vector<NullDirection> analytic;
  std::vector<ExpectedBlock> expected;
  int held = 0;
  // Relative agreement of the finite standard deviations with sigma: exact unless a held direction
  // leans into an observable block (then its variance shrinks by the square of the lean).
  double sigma_relative = 1e-9;
};

Eigen::VectorXd vec(std::initializer_list<double> v) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double x : v) out(i++) = x;
  return out;
}

Eigen::MatrixXd informationOf(const GateCase& c) {
  const Eigen::VectorXd t = tolerancesOf(c.kind);
  Eigen::MatrixXd I = Eigen::MatrixXd::Zero(t.size(), t.size());
  for (Eigen::Index i = 0; i < t.size(); ++i) {
    const double s = c.sigma_in_tolerances[static_cast<std::size_t>(i)];
    if (s > 0.0) I(i, i) = 1.0 / std::pow(s * t(i), 2);
  }
  return I;
}

class CalibrationGateTest : public ::testing::TestWithParam<GateCase> {};

TEST_P(CalibrationGateTest, GivesTheKnownVerdicts) {
  const GateCase& c = GetParam();
  const GateResult out = applyObservabilityGate(informationOf(c), c.analytic, c.kind, kTolerances);
  const Eigen::VectorXd t = tolerancesOf(c.kind);
  EXPECT_EQ(static_cast<int>(out.held_directions.size()), c.held);
  ASSERT_EQ(out.parameters.size(), c.expected.size());
  for (std::size_t k = 0; k < c.expected.size(); ++k) {
    const ExpectedBlock& e = c.expected[k];
    const ParameterReport& p = out.parameters[k];
    SCOPED_TRACE(calibrationBlockName(e.block));
    EXPECT_EQ(p.block, e.block);
    EXPECT_EQ(p.offset, e.offset);
    EXPECT_EQ(p.verdict, e.verdict);
    EXPECT_EQ(p.trusted, e.verdict == Verdict::kObservable);
    EXPECT_DOUBLE_EQ(p.tolerance, t(p.offset));
    ASSERT_EQ(p.unobservable_directions.size(), e.unobservable.size());
    for (std::size_t j = 0; j < e.unobservable.size(); ++j) {
      EXPECT_LT((p.unobservable_directions[j] - e.unobservable[j]).norm(), 1e-9)
          << p.unobservable_directions[j].transpose();
    }
    for (int a = 0; a < p.stddev.size(); ++a) {
      const bool infinite = std::count(e.infinite_axes.begin(), e.infinite_axes.end(), a) > 0;
      EXPECT_EQ(std::isinf(p.stddev(a)), infinite) << "axis " << a;
      EXPECT_EQ(std::isinf(out.covariance(p.offset + a, p.offset + a)), infinite) << "axis " << a;
      if (infinite) continue;
      // Off the held span the covariance is the inverse information: sigma per axis.
      const double sigma = c.sigma_in_tolerances[static_cast<std::size_t>(p.offset + a)] * t(p.offset + a);
      if (e.verdict != Verdict::kUnobservable) {
        EXPECT_NEAR(p.stddev(a), sigma, c.sigma_relative * sigma) << "axis " << a;
      }
    }
    if (e.weak_axis) {
      ASSERT_FALSE(p.weak_axes.empty());
      EXPECT_EQ(p.weak_axes.front().direction, Eigen::VectorXd::Unit(p.stddev.size(), *e.weak_axis));
      EXPECT_DOUBLE_EQ(p.weak_axes.front().standard_deviation, p.stddev(*e.weak_axis));
    } else {
      EXPECT_TRUE(p.weak_axes.empty());
    }
    std::vector<NullDirectionKind> causes;
    for (const NullDirection& d : p.unobservable_causes) causes.push_back(d.kind);
    EXPECT_EQ(causes, e.causes);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, CalibrationGateTest,
    ::testing::Values(
        GateCase{"FullRank",
                 GlobalSensorKind::kPose,
                 {0.1, 0.2, 0.3, 0.1, 0.5, 0.9, 0.4},
                 {},
                 {{kRot, 0, Verdict::kObservable, {}, {}, {}, {}},
                  {kTrans, 3, Verdict::kObservable, {}, {}, {}, {}},
                  {kTime, 6, Verdict::kObservable, {}, {}, {}, {}}}},
        // One-axis rotation about z: the lever arm's z is unobservable (docs/derivations.md (D51)).
        GateCase{"OneNullDirectionInOneBlock",
                 GlobalSensorKind::kPose,
                 {0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1},
                 {analytic(MotionClass::kOneAxisRotation, kAlongAxis, vec({0, 0, 0, 0, 0, -1, 0}))},
                 {{kRot, 0, Verdict::kObservable, {}, {}, {}, {}},
                  {kTrans, 3, Verdict::kUnobservable, {vec({0, 0, 1})}, {2}, {}, {kAlongAxis}},
                  {kTime, 6, Verdict::kObservable, {}, {}, {}, {}}},
                 1},
        // A constant body twist without rotation (velocity v_b): tau trades against the lever arm
        // along v_b. At 10 m/s a time step of one tolerance (2 ms) moves the sensor by one tolerance
        // (2 cm): both blocks share the direction.
        GateCase{"CoupledTimeOffsetAndTranslation",
                 GlobalSensorKind::kPose,
                 {0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1},
                 {analytic(MotionClass::kConstantAngularAndLinearVelocity, kAlongTwist, vec({0, 0, 0, -10.0, 0, 0, 1}))},
                 {{kRot, 0, Verdict::kObservable, {}, {}, {}, {}},
                  {kTrans, 3, Verdict::kUnobservable, {vec({1, 0, 0})}, {0}, {}, {kAlongTwist}},
                  {kTime, 6, Verdict::kUnobservable, {vec({1})}, {0}, {}, {kAlongTwist}}},
                 1},
        // At 0.5 m/s the same direction is 0.05 of a translation tolerance per time tolerance:
        // below the block share, so only the time offset is unobservable; translation x stays finite.
        GateCase{"CoupledDirectionBelowTheBlockShare",
                 GlobalSensorKind::kPose,
                 {0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1},
                 {analytic(MotionClass::kConstantAngularAndLinearVelocity, kAlongTwist, vec({0, 0, 0, -0.5, 0, 0, 1}))},
                 {{kRot, 0, Verdict::kObservable, {}, {}, {}, {}},
                  {kTrans, 3, Verdict::kObservable, {}, {}, {}, {}},
                  {kTime, 6, Verdict::kUnobservable, {vec({1})}, {0}, {}, {kAlongTwist}}},
                 1,
                 3e-3},  // the held direction leans 0.05 into translation x: sqrt(1 - 0.05^2)
        GateCase{"WeakAxis",
                 GlobalSensorKind::kPose,
                 {0.1, 0.1, 0.1, 0.5, 3.0, 2.0, 0.1},
                 {},
                 {{kRot, 0, Verdict::kObservable, {}, {}, {}, {}},
                  {kTrans, 3, Verdict::kWeaklyObservable, {}, {}, 1, {}},
                  {kTime, 6, Verdict::kObservable, {}, {}, {}, {}}}},
        // No information on the rotation's y axis and no analytic direction to explain it.
        GateCase{"NumericallyNullDirection",
                 GlobalSensorKind::kPose,
                 {0.1, 0.0, 0.1, 0.1, 0.1, 0.1, 0.1},
                 {},
                 {{kRot, 0, Verdict::kUnobservable, {vec({0, 1, 0})}, {1}, {}, {}},
                  {kTrans, 3, Verdict::kObservable, {}, {}, {}, {}},
                  {kTime, 6, Verdict::kObservable, {}, {}, {}, {}}},
                 1},
        // A position sensor: (dr, dtau), the translation from offset 0; planar motion leaves the
        // lever-arm height unobservable; a weak time offset.
        GateCase{"PositionSensorLayout",
                 GlobalSensorKind::kPosition,
                 {0.1, 0.1, 0.1, 1.5},
                 {analytic(MotionClass::kOneAxisRotation, kAlongAxis, vec({0, 0, 1, 0}))},
                 {{kTrans, 0, Verdict::kUnobservable, {vec({0, 0, 1})}, {2}, {}, {kAlongAxis}},
                  {kTime, 3, Verdict::kWeaklyObservable, {}, {}, 0, {}}},
                 1}),
    [](const ::testing::TestParamInfo<GateCase>& param_info) { return std::string(param_info.param.name); });

TEST(CalibrationGateInputTest, RejectsAnInformationOfTheWrongSize) {
  EXPECT_THROW(applyObservabilityGate(Eigen::MatrixXd::Identity(4, 4), {}, GlobalSensorKind::kPose, kTolerances),
               InvalidArgument);
  Eigen::MatrixXd nan = Eigen::MatrixXd::Identity(4, 4);
  nan(0, 0) = NAN;
  EXPECT_THROW(applyObservabilityGate(nan, {}, GlobalSensorKind::kPosition, kTolerances), InvalidArgument);
}

}  // namespace
}  // namespace obscal
