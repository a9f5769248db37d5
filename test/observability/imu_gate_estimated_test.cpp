// The calibrator's gate rule (block_verdict.h, kEstimatedCriterion) on the IMU configurations'
// analytic directions evaluated on ESTIMATED motion: poses of planar driving with a roll/pitch
// jitter well inside the motion tolerance (the data are not exactly planar, so the structural
// nullspace is empty), turned into an IMU window (imuSensorWindowFromPoses), classified within
// tolerances; the analytic directions' calibration rows, orthonormalised, make reportBlock hold the
// lever-arm height (D92) and only it, for D, E and F alike.
#include <cmath>
#include <random>
#include <string>

#include <Eigen/SVD>
#include <gtest/gtest.h>

#include "obscal/core/trajectory.h"
#include "obscal/observability/block_verdict.h"
#include "obscal/observability/imu_null_directions.h"
#include "obscal/observability/imu_sensor_systems.h"
#include "obscal/observability/observability_analysis.h"
#include "obscal/simulation/motion.h"

namespace obscal::test {
namespace {

struct Layout {
  std::string name;
  int offset;  // first calibration column
  std::vector<std::pair<CalibrationBlock, int>> blocks;
};

std::vector<Layout> layouts() {
  using B = CalibrationBlock;
  return {{"D", ImuSensorColumns::kPoseExtrinsicRotation, {{B::kExtrinsicRotation, 3}, {B::kExtrinsicTranslation, 3}, {B::kTimeOffset, 1}}},
          {"E", ImuSensorColumns::kPositionLeverArm, {{B::kExtrinsicTranslation, 3}, {B::kTimeOffset, 1}}},
          {"F", ImuSensorColumns::kOdometryExtrinsicRotation, {{B::kExtrinsicRotation, 3}, {B::kExtrinsicTranslation, 3}, {B::kTimeOffset, 1}}}};
}

double tolerance(CalibrationBlock block, const ParameterTolerances& t) {
  return block == CalibrationBlock::kExtrinsicRotation ? t.rotation_rad
         : block == CalibrationBlock::kExtrinsicTranslation ? t.translation_m : t.time_s;
}

TEST(ImuGateEstimatedTest, NoisyPlanarDrivingHoldsTheLeverArmHeight) {
  simulation::MotionOptions options;
  options.duration_s = 20.0;
  const simulation::Motion motion = simulation::makeMotion(simulation::MotionType::kPlanar, options);
  std::mt19937 rng(20261215);
  std::normal_distribution<double> jitter(0.0, 0.02 * M_PI / 180.0);  // roll/pitch of 0.02 deg
  std::vector<StampedPose> poses;
  for (int k = 0; k <= 400; ++k) {
    const Timestamp t = motion.startTime() + fromSeconds(0.05 * k);
    const SE3 T = motion.stateAt(t).T_ab;
    poses.push_back({t, SE3(T.rotation() * SO3::Exp(Eigen::Vector3d(jitter(rng), jitter(rng), 0.0)), T.translation())});
  }
  const ImuSensorWindow window = imuSensorWindowFromPoses(samplesFromTrajectory(Trajectory(poses)));
  const MotionClassification classification = classifyImuWindow(window, MotionTolerances());
  ASSERT_TRUE(classification.has(MotionClass::kOneAxisRotation));

  const SE3 T_bc(SO3::Exp(Eigen::Vector3d(0.1, 0.2, -0.3)), Eigen::Vector3d(0.3, -0.2, 0.15));
  const ParameterTolerances tolerances;
  for (const Layout& layout : layouts()) {
    SCOPED_TRACE(layout.name);
    const std::vector<NullDirection> directions =
        layout.name == "D"   ? imuPoseNullDirections(window, classification, MotionTolerances())
        : layout.name == "E" ? imuPositionNullDirections(window, classification, T_bc.translation(), MotionTolerances())
                             : imuOdometryNullDirections(window, classification, MotionTolerances());
    // The structural analysis of the jittered data sees no null calibration direction: the gate's
    // analytic directions are what holds the height.
    const ObservabilitySystem system = layout.name == "D"   ? buildImuPoseSystem(window, T_bc, GlobalPoseNoise())
                                       : layout.name == "E" ? buildImuPositionSystem(window, T_bc.translation(), 0.01)
                                                            : buildImuOdometrySystem(window, T_bc, PoseIncrementNoise());
    EXPECT_NE(analyseObservability(system, tolerances).findBlock(CalibrationBlock::kExtrinsicTranslation)->verdict,
              Verdict::kUnobservable);

    // Calibration rows of the directions, in tolerance units, orthonormalised (clear components only).
    int n = 0;
    for (const auto& b : layout.blocks) n += b.second;
    Eigen::VectorXd scale(n);
    int offset = 0;
    for (const auto& b : layout.blocks) {
      scale.segment(offset, b.second).setConstant(tolerance(b.first, tolerances));
      offset += b.second;
    }
    std::vector<Eigen::VectorXd> parts;
    for (const NullDirection& d : directions) {
      const Eigen::VectorXd part = d.vector.segment(layout.offset, n).cwiseQuotient(scale);
      if (part.norm() > 0.0) parts.push_back(part.normalized());
    }
    ASSERT_FALSE(parts.empty());
    Eigen::MatrixXd M(n, static_cast<Eigen::Index>(parts.size()));
    for (std::size_t k = 0; k < parts.size(); ++k) M.col(static_cast<Eigen::Index>(k)) = parts[k];
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(M, Eigen::ComputeThinU);
    int rank = 0;
    for (Eigen::Index k = 0; k < svd.singularValues().size(); ++k) rank += svd.singularValues()(k) > 0.1 ? 1 : 0;
    const Eigen::MatrixXd basis = svd.matrixU().leftCols(rank);

    offset = 0;
    for (const auto& [block, size] : layout.blocks) {
      const CalibrationBlockReport report =
          reportBlock(block, tolerance(block, tolerances), basis.middleRows(offset, size),
                      0.01 * Eigen::MatrixXd::Identity(size, size), kEstimatedCriterion);
      if (block == CalibrationBlock::kExtrinsicTranslation) {
        EXPECT_EQ(report.verdict, Verdict::kUnobservable);
        ASSERT_EQ(report.unobservable_directions.size(), 1u);
        EXPECT_GT(std::abs(report.unobservable_directions[0](2)), 0.999);  // the vertical axis
        EXPECT_TRUE(std::isinf(report.standard_deviation(2)));
        EXPECT_TRUE(std::isfinite(report.standard_deviation(0)));
      } else {
        EXPECT_EQ(report.verdict, Verdict::kObservable) << calibrationBlockName(block);
      }
      offset += size;
    }
  }
}

}  // namespace
}  // namespace obscal::test
