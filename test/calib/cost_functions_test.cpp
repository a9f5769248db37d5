// The calibrator's Ceres cost functions: the Jacobians Ceres sees (ambient Jacobian times the
// manifold's PlusJacobian) against central differences through the project's own perturbations.
#include "obscal/calib/cost_functions.h"

#include <random>

#include <gtest/gtest.h>

#include "cost_function_jacobians.h"
#include "random_elements.h"

namespace obscal {
namespace {

using test::ceresTangentJacobian;
using test::numericPoseJacobian;
using test::parametersOf;
using test::residualWith;

Eigen::MatrixXd numericLeverJacobian(const ceres::CostFunction& cost, const std::vector<const double*>& blocks,
                                     std::size_t k) {
  return test::numericEuclideanJacobian<3>(cost, blocks, k);
}

Eigen::MatrixXd numericScalarJacobian(const ceres::CostFunction& cost, const std::vector<const double*>& blocks,
                                      std::size_t k) {
  return test::numericEuclideanJacobian<1>(cost, blocks, k);
}

struct Poses {
  SE3 T_i, T_j, T_bc;
  BodyTwist twist;
  double tau;
};

std::vector<Poses> cases() {
  std::mt19937 rng(211);
  std::vector<Poses> out;
  out.push_back({SE3(), SE3(), SE3(), BodyTwist{}, 0.0});
  for (int k = 0; k < 3; ++k) {
    out.push_back({SE3::Exp(test::tangentWithAngle<SE3>(rng, 1.0)), SE3::Exp(test::tangentWithAngle<SE3>(rng, 2.0)),
                   SE3::Exp(test::tangentWithAngle<SE3>(rng, 0.7)),
                   BodyTwist{test::randomVector(rng, 3, 1.0), test::randomVector(rng, 3, 2.0)}, 0.04 * (k + 1)});
  }
  out.push_back({SE3::Exp(test::tangentWithAngle<SE3>(rng, M_PI - 1e-6)), SE3::Exp(test::tangentWithAngle<SE3>(rng, 0.3)),
                 SE3::Exp(test::tangentWithAngle<SE3>(rng, M_PI - 1e-6)),
                 BodyTwist{Eigen::Vector3d(0, 0, 4), Eigen::Vector3d(2, 0, 0)}, -0.3});
  return out;
}

Matrix6d someCovariance() {
  Vector6d d;
  d << 1e-4, 2e-4, 1.5e-4, 4e-4, 3e-4, 5e-4;
  Matrix6d P = d.asDiagonal();
  P(0, 1) = P(1, 0) = 2e-5;
  P(3, 5) = P(5, 3) = -1e-4;
  return P;
}

TEST(CostFunctionsTest, RelativePoseCostJacobiansMatchCentralDifferences) {
  for (const Poses& p : cases()) {
    const SE3 measured = (p.T_i.inverse() * p.T_j).plus(Vector6d::Constant(0.01));
    const RelativePoseCost cost(measured, someCovariance());
    const auto x_i = parametersOf(p.T_i), x_j = parametersOf(p.T_j);
    const std::vector<const double*> blocks = {x_i.data(), x_j.data()};
    EXPECT_JACOBIAN_NEAR(ceresTangentJacobian(cost, blocks, 0, true), numericPoseJacobian(cost, blocks, 0), 1e-6);
    EXPECT_JACOBIAN_NEAR(ceresTangentJacobian(cost, blocks, 1, true), numericPoseJacobian(cost, blocks, 1), 1e-6);
  }
}

// Every combination of the nuisances, at frames and scales from zero to large.
TEST(CostFunctionsTest, RelativePoseNuisanceCostJacobiansMatchCentralDifferences) {
  const std::vector<Eigen::Vector3d> frames = {Eigen::Vector3d::Zero(), Eigen::Vector3d(0.02, -0.01, 0.03),
                                               Eigen::Vector3d(0.4, 0.9, -0.3)};
  const std::vector<Eigen::Vector2d> scales = {Eigen::Vector2d::Zero(), Eigen::Vector2d(0.03, -0.01),
                                               Eigen::Vector2d(-0.3, 0.2)};
  for (const Poses& p : cases()) {
    const SE3 measured = (p.T_i.inverse() * p.T_j).plus(Vector6d::Constant(0.01));
    const auto x_i = parametersOf(p.T_i), x_j = parametersOf(p.T_j);
    for (const bool frame : {false, true}) {
      for (const bool scale : {false, true}) {
        if (!frame && !scale) continue;
        for (std::size_t v = 0; v < frames.size(); ++v) {
          const RelativePoseNuisanceCost cost(measured, someCovariance(), {frame, scale, 1.7});
          std::vector<const double*> blocks = {x_i.data(), x_j.data()};
          if (frame) blocks.push_back(frames[v].data());
          if (scale) blocks.push_back(scales[v].data());
          EXPECT_JACOBIAN_NEAR(ceresTangentJacobian(cost, blocks, 0, true), numericPoseJacobian(cost, blocks, 0), 1e-6);
          EXPECT_JACOBIAN_NEAR(ceresTangentJacobian(cost, blocks, 1, true), numericPoseJacobian(cost, blocks, 1), 1e-6);
          if (frame) {
            EXPECT_JACOBIAN_NEAR(ceresTangentJacobian(cost, blocks, 2, false), numericLeverJacobian(cost, blocks, 2), 1e-6);
          }
          if (scale) {
            const std::size_t k = frame ? 3 : 2;
            EXPECT_JACOBIAN_NEAR(ceresTangentJacobian(cost, blocks, k, false),
                                 (test::numericEuclideanJacobian<2>(cost, blocks, k)), 1e-6);
          }
        }
      }
    }
  }
}

// At zero frame and scale the increment is the plain one.
TEST(CostFunctionsTest, RelativePoseNuisanceCostAtZeroNuisancesIsRelativePoseCost) {
  for (const Poses& p : cases()) {
    const SE3 measured = (p.T_i.inverse() * p.T_j).plus(Vector6d::Constant(0.01));
    const RelativePoseCost plain(measured, someCovariance());
    const RelativePoseNuisanceCost with_nuisances(measured, someCovariance(), {true, true, 2.5});
    const auto x_i = parametersOf(p.T_i), x_j = parametersOf(p.T_j);
    const Eigen::Vector3d eps = Eigen::Vector3d::Zero();
    const Eigen::Vector2d scale = Eigen::Vector2d::Zero();
    const std::vector<const double*> blocks2 = {x_i.data(), x_j.data()};
    const std::vector<const double*> blocks4 = {x_i.data(), x_j.data(), eps.data(), scale.data()};
    Vector6d r2, r4;
    plain.Evaluate(blocks2.data(), r2.data(), nullptr);
    with_nuisances.Evaluate(blocks4.data(), r4.data(), nullptr);
    EXPECT_LT((r2 - r4).norm(), 1e-12);
  }
}

// The scale multiplies the measured translation by 1 + a + b tau: the increment of poses whose
// displacement is that much longer fits exactly.
TEST(CostFunctionsTest, RelativePoseNuisanceCostScaleLengthensTheMeasuredTranslation) {
  const SE3 T_i = SE3::Exp((Vector6d() << 0.1, -0.2, 0.3, 1.0, 2.0, -0.5).finished());
  const SE3 measured = SE3::Exp((Vector6d() << 0.05, 0.02, -0.1, 0.4, -0.3, 0.2).finished());
  const double tau_min = 1.5;
  const Eigen::Vector2d scale(0.02, 0.01);
  const double s = 1.0 + scale[0] + scale[1] * tau_min;
  const SE3 T_j = T_i * SE3(measured.rotation(), s * measured.translation());
  const RelativePoseNuisanceCost cost(measured, someCovariance(), {false, true, tau_min});
  const auto x_i = parametersOf(T_i), x_j = parametersOf(T_j);
  const std::vector<const double*> blocks = {x_i.data(), x_j.data(), scale.data()};
  Vector6d r;
  cost.Evaluate(blocks.data(), r.data(), nullptr);
  EXPECT_LT(r.norm(), 1e-9);
  const Eigen::Vector2d no_scale = Eigen::Vector2d::Zero();
  const std::vector<const double*> unscaled = {x_i.data(), x_j.data(), no_scale.data()};
  cost.Evaluate(unscaled.data(), r.data(), nullptr);
  EXPECT_GT(r.norm(), 0.1);
}

TEST(CostFunctionsTest, GlobalPoseCostJacobiansMatchCentralDifferences) {
  for (const Poses& p : cases()) {
    const SE3 measured = (p.T_i * p.T_bc).plus(Vector6d::Constant(-0.02));
    const GlobalPoseCost cost(measured, someCovariance(), p.twist, 1'000'000'000, 1'000'000'000 + 5'000'000);
    const auto x = parametersOf(p.T_i), x_bc = parametersOf(p.T_bc);
    const double tau = p.tau;
    const std::vector<const double*> blocks = {x.data(), x_bc.data(), &tau};
    EXPECT_JACOBIAN_NEAR(ceresTangentJacobian(cost, blocks, 0, true), numericPoseJacobian(cost, blocks, 0), 1e-6);
    EXPECT_JACOBIAN_NEAR(ceresTangentJacobian(cost, blocks, 1, true), numericPoseJacobian(cost, blocks, 1), 1e-6);
    EXPECT_JACOBIAN_NEAR(ceresTangentJacobian(cost, blocks, 2, false), numericScalarJacobian(cost, blocks, 2), 1e-6);
  }
}

TEST(CostFunctionsTest, GlobalPositionCostJacobiansMatchCentralDifferences) {
  for (const Poses& p : cases()) {
    const Eigen::Vector3d measured = (p.T_i * p.T_bc).translation() + Eigen::Vector3d(0.01, -0.02, 0.03);
    const GlobalPositionCost cost(measured, someCovariance().bottomRightCorner<3, 3>(), p.twist, 2'000'000'000,
                                  2'000'000'000 - 3'000'000);
    const auto x = parametersOf(p.T_i);
    const Eigen::Vector3d lever = p.T_bc.translation();
    const double tau = p.tau;
    const std::vector<const double*> blocks = {x.data(), lever.data(), &tau};
    EXPECT_JACOBIAN_NEAR(ceresTangentJacobian(cost, blocks, 0, true), numericPoseJacobian(cost, blocks, 0), 1e-6);
    EXPECT_JACOBIAN_NEAR(ceresTangentJacobian(cost, blocks, 1, false), numericLeverJacobian(cost, blocks, 1), 1e-6);
    EXPECT_JACOBIAN_NEAR(ceresTangentJacobian(cost, blocks, 2, false), numericScalarJacobian(cost, blocks, 2), 1e-6);
  }
}

// The IMU keyframe's costs with the velocity as a state (D109): every block against central
// differences, and the prediction equal to the body-twist cost's at v_ba_b = C_ab^T v_ba_a.
TEST(CostFunctionsTest, GlobalCostsAtVelocityJacobiansMatchCentralDifferences) {
  for (const Poses& p : cases()) {
    const Eigen::Vector3d v_ba_a = p.T_i.rotation().act(p.twist.v_ba_b);
    const auto x = parametersOf(p.T_i), x_bc = parametersOf(p.T_bc);
    const double tau = p.tau;
    const SE3 measured = (p.T_i * p.T_bc).plus(Vector6d::Constant(-0.02));
    const GlobalPoseAtVelocityCost pose(measured, someCovariance(), p.twist.omega_ba_b, 1'000'000'000,
                                        1'000'000'000 + 5'000'000);
    const std::vector<const double*> pose_blocks = {x.data(), v_ba_a.data(), x_bc.data(), &tau};
    EXPECT_JACOBIAN_NEAR(ceresTangentJacobian(pose, pose_blocks, 0, true), numericPoseJacobian(pose, pose_blocks, 0),
                         1e-6);
    EXPECT_JACOBIAN_NEAR(ceresTangentJacobian(pose, pose_blocks, 1, false),
                         numericLeverJacobian(pose, pose_blocks, 1), 1e-6);
    EXPECT_JACOBIAN_NEAR(ceresTangentJacobian(pose, pose_blocks, 2, true), numericPoseJacobian(pose, pose_blocks, 2),
                         1e-6);
    EXPECT_JACOBIAN_NEAR(ceresTangentJacobian(pose, pose_blocks, 3, false),
                         numericScalarJacobian(pose, pose_blocks, 3), 1e-6);
    const GlobalPoseCost body_twist(measured, someCovariance(), p.twist, 1'000'000'000, 1'000'000'000 + 5'000'000);
    const std::vector<const double*> body_blocks = {x.data(), x_bc.data(), &tau};
    EXPECT_LT((residualWith(pose, pose_blocks, 0, x.data()) - residualWith(body_twist, body_blocks, 0, x.data())).norm(),
              1e-12);

    const Eigen::Vector3d lever = p.T_bc.translation();
    const Eigen::Vector3d position = (p.T_i * p.T_bc).translation() + Eigen::Vector3d(0.01, -0.02, 0.03);
    const GlobalPositionAtVelocityCost gps(position, someCovariance().bottomRightCorner<3, 3>(), p.twist.omega_ba_b,
                                           2'000'000'000, 2'000'000'000 - 3'000'000);
    const std::vector<const double*> gps_blocks = {x.data(), v_ba_a.data(), lever.data(), &tau};
    EXPECT_JACOBIAN_NEAR(ceresTangentJacobian(gps, gps_blocks, 0, true), numericPoseJacobian(gps, gps_blocks, 0), 1e-6);
    EXPECT_JACOBIAN_NEAR(ceresTangentJacobian(gps, gps_blocks, 1, false), numericLeverJacobian(gps, gps_blocks, 1),
                         1e-6);
    EXPECT_JACOBIAN_NEAR(ceresTangentJacobian(gps, gps_blocks, 2, false), numericLeverJacobian(gps, gps_blocks, 2),
                         1e-6);
    EXPECT_JACOBIAN_NEAR(ceresTangentJacobian(gps, gps_blocks, 3, false), numericScalarJacobian(gps, gps_blocks, 3),
                         1e-6);
  }
}

TEST(CostFunctionsTest, OdometryIncrementAtVelocityJacobiansMatchCentralDifferences) {
  for (const Poses& p : cases()) {
    const Eigen::Vector3d v_i = p.T_i.rotation().act(p.twist.v_ba_b);
    const Eigen::Vector3d v_j = p.T_j.rotation().act(Eigen::Vector3d(-0.5, 0.3, 1.2));
    const auto x_i = parametersOf(p.T_i), x_j = parametersOf(p.T_j), x_bc = parametersOf(p.T_bc);
    const double tau = p.tau;
    const SE3 measured = ((p.T_i * p.T_bc).inverse() * (p.T_j * p.T_bc)).plus(Vector6d::Constant(0.03));
    const OdometryIncrementAtVelocityCost cost(measured, someCovariance(),
                                               {p.twist.omega_ba_b, 1'000'000'000, 1'000'000'000 + 5'000'000},
                                               {Eigen::Vector3d(0.2, -0.4, 0.9), 1'050'000'000, 1'050'000'000 - 2'000'000});
    const std::vector<const double*> blocks = {x_i.data(), v_i.data(), x_j.data(), v_j.data(), x_bc.data(), &tau};
    for (int b : {0, 2, 4}) {
      EXPECT_JACOBIAN_NEAR(ceresTangentJacobian(cost, blocks, b, true), numericPoseJacobian(cost, blocks, b), 1e-6);
    }
    for (int b : {1, 3}) {
      EXPECT_JACOBIAN_NEAR(ceresTangentJacobian(cost, blocks, b, false), numericLeverJacobian(cost, blocks, b), 1e-6);
    }
    EXPECT_JACOBIAN_NEAR(ceresTangentJacobian(cost, blocks, 5, false), numericScalarJacobian(cost, blocks, 5), 1e-6);
  }
}

TEST(CostFunctionsTest, PoseAnchorJacobianMatchesCentralDifferences) {
  for (const Poses& p : cases()) {
    const PoseAnchorCost cost(p.T_j, 0.01, 0.02);
    const auto x = parametersOf(p.T_i);
    const std::vector<const double*> blocks = {x.data()};
    EXPECT_JACOBIAN_NEAR(ceresTangentJacobian(cost, blocks, 0, true), numericPoseJacobian(cost, blocks, 0), 1e-6);
  }
}

// The increment sees neither world: moving both keyframes (and velocities) by one rigid motion of
// the world leaves the residual unchanged.
TEST(CostFunctionsTest, OdometryIncrementIgnoresTheWorld) {
  const Poses p = cases()[2];
  const SE3 world(SO3::Exp(Eigen::Vector3d(0.3, -0.7, 1.9)), Eigen::Vector3d(4.0, -1.0, 2.5));
  const Eigen::Vector3d v_i(0.4, 1.0, -0.3), v_j(-0.2, 0.8, 0.1);
  const double tau = p.tau;
  const SE3 measured = (p.T_i * p.T_bc).inverse() * (p.T_j * p.T_bc);
  const OdometryIncrementAtVelocityCost cost(measured, someCovariance(), {p.twist.omega_ba_b, 0, 3'000'000},
                                             {Eigen::Vector3d(0.1, 0.2, 0.3), 100'000'000, 98'000'000});
  auto residual = [&](const SE3& W) {
    const auto x_i = parametersOf(W * p.T_i), x_j = parametersOf(W * p.T_j), x_bc = parametersOf(p.T_bc);
    const Eigen::Vector3d wv_i = W.rotation().act(v_i), wv_j = W.rotation().act(v_j);
    const std::vector<const double*> blocks = {x_i.data(), wv_i.data(), x_j.data(), wv_j.data(), x_bc.data(), &tau};
    Vector6d r;
    cost.Evaluate(blocks.data(), r.data(), nullptr);
    return r;
  };
  EXPECT_LT((residual(world) - residual(SE3())).norm(), 1e-9);
  EXPECT_GT(residual(SE3()).norm(), 0.0) << "the time shifts make the increment differ from the measured one";
}

TEST(CostFunctionsTest, ResidualsAreWhitened) {
  // With covariance sigma^2 I, the residual is the error divided by sigma.
  const SE3 T(SO3::Exp(Eigen::Vector3d(0.1, 0.2, 0.3)), Eigen::Vector3d(1, 2, 3));
  const Eigen::Vector3d measured = T.translation() + Eigen::Vector3d(0.03, 0.0, 0.0);
  const GlobalPositionCost cost(measured, 0.01 * 0.01 * Eigen::Matrix3d::Identity(), BodyTwist{}, 0, 0);
  const auto x = parametersOf(T);
  const Eigen::Vector3d lever = Eigen::Vector3d::Zero();
  const double tau = 0.0;
  const std::vector<const double*> blocks = {x.data(), lever.data(), &tau};
  EXPECT_NEAR(residualWith(cost, blocks, 0, x.data())(0), 3.0, 1e-12);
}

}  // namespace
}  // namespace obscal
