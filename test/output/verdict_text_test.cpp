// The reason and advice users read (tools/output/verdict_text.h), from the calibrator's structured
// causes: the texts the engine used to write itself, now made in the output layer.
#include "obscal/output/verdict_text.h"

#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

namespace obscal {
namespace {

ParameterReport report(CalibrationBlock block, Verdict verdict, Eigen::VectorXd stddev, double tolerance) {
  ParameterReport p;
  p.block = block;
  p.verdict = verdict;
  p.trusted = verdict == Verdict::kObservable;
  p.stddev = std::move(stddev);
  p.tolerance = tolerance;
  return p;
}

NullDirection cause(NullDirectionKind kind, const Eigen::Vector3d& axis) {
  NullDirection d;
  d.kind = kind;
  d.axis = axis;
  return d;
}

struct TextCase {
  const char* name;
  ParameterReport report;
  std::string reason;
  std::string advice;
};

class VerdictTextTest : public ::testing::TestWithParam<TextCase> {};

TEST_P(VerdictTextTest, WordsTheCauses) {
  EXPECT_EQ(output::parameterReason(GetParam().report), GetParam().reason);
  EXPECT_EQ(output::parameterAdvice(GetParam().report), GetParam().advice);
}

const double kInf = std::numeric_limits<double>::infinity();

ParameterReport unobservableByTwoCauses() {
  ParameterReport p = report(CalibrationBlock::kExtrinsicTranslation, Verdict::kUnobservable,
                             Eigen::Vector3d(0.001, 0.001, kInf), 0.02);
  // Repeats (two windows of the same class) are worded once.
  p.unobservable_causes = {cause(NullDirectionKind::kPositionAlongRotationAxis, Eigen::Vector3d::UnitZ()),
                           cause(NullDirectionKind::kPositionAlongRotationAxis, Eigen::Vector3d::UnitZ()),
                           cause(NullDirectionKind::kImuPositionAlongRotationAxis, Eigen::Vector3d::Zero())};
  return p;
}

ParameterReport weakRotation() {
  ParameterReport p = report(CalibrationBlock::kExtrinsicRotation, Verdict::kWeaklyObservable,
                             Eigen::Vector3d(0.001, 0.01, 0.002), 0.5 * M_PI / 180.0);
  p.weak_axes = {{Eigen::Vector3d::UnitY(), 0.01}};
  return p;
}

ParameterReport weakTime() {
  ParameterReport p =
      report(CalibrationBlock::kTimeOffset, Verdict::kWeaklyObservable, Eigen::VectorXd::Constant(1, 0.005), 0.002);
  p.weak_axes = {{Eigen::VectorXd::Ones(1), 0.005}};
  return p;
}

ParameterReport rejectedByHalves() {
  ParameterReport p =
      report(CalibrationBlock::kTimeOffset, Verdict::kObservable, Eigen::VectorXd::Constant(1, 1e-4), 0.002);
  p.trusted = false;
  p.halves_disagreement = HalvesDisagreement{12.5, Eigen::VectorXd::Constant(1, 0.003)};
  return p;
}

ParameterReport unconverged() {
  ParameterReport p =
      report(CalibrationBlock::kTimeOffset, Verdict::kObservable, Eigen::VectorXd::Constant(1, 1e-4), 0.002);
  p.trusted = false;
  p.solver_issue = "the solver did not converge in 50 iterations";
  return p;
}

const std::string kWeakAdvice =
    "record longer, or with more varied motion (faster turns about several axes, speed changes)";

INSTANTIATE_TEST_SUITE_P(
    Cases, VerdictTextTest,
    ::testing::Values(
        TextCase{"Unobservable", unobservableByTwoCauses(),
                 "robot position and extrinsic translation shift together along the rotation axis (0.000, 0.000, "
                 "1.000) (body); IMU position and extrinsic translation shift together along the rotation axis (body)",
                 "rotate about a second axis"},
        TextCase{"NumericallyNull",
                 report(CalibrationBlock::kTimeOffset, Verdict::kUnobservable, Eigen::VectorXd::Constant(1, kInf),
                        0.002),
                 "the data carry no information along this direction",
                 "move the body with rotation about several axes and varying speed"},
        TextCase{"WeakAxisInDegrees", weakRotation(),
                 "posterior standard deviation 0.572958 deg exceeds the tolerance 0.5 deg along axis y", kWeakAdvice},
        TextCase{"WeakTimeOffsetHasNoAxis", weakTime(),
                 "posterior standard deviation 0.005 s exceeds the tolerance 0.002 s", kWeakAdvice},
        TextCase{"Observable",
                 report(CalibrationBlock::kExtrinsicTranslation, Verdict::kObservable,
                        Eigen::Vector3d::Constant(0.001), 0.02),
                 "determined by the motion to within tolerance", ""},
        TextCase{"RejectedBySplitHalves", rejectedByHalves(),
                 "the two halves of the recording disagree by 12.5 standard deviations (difference 0.003), far beyond "
                 "their reported uncertainty: the noise model does not describe the data",
                 "check the data for drift, jumps or a changing time offset; record longer or repeat the recording"},
        TextCase{"SolverStoppedEarly", unconverged(),
                 "the solver did not converge in 50 iterations; determined by the motion to within tolerance",
                 "allow the solver more iterations (--max-iterations), or check the data for jumps and gross "
                 "outliers"}),
    [](const ::testing::TestParamInfo<TextCase>& param_info) { return std::string(param_info.param.name); });

}  // namespace
}  // namespace obscal
