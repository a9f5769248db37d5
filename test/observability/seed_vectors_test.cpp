// The source derivation's analytic null vectors checked directly (M_k n = 0 on the stacked matrix,
// independent of any SVD), where they are wrong or depend on a convention: each test shows the
// source's vector failing and the corrected one holding. docs/derivations.md (D2, D52, D55 and
// section 9) and docs/observability.md "Seed discrepancies" cite them.
#include <gtest/gtest.h>

#include "nullspace_expectations.h"
#include "obscal/observability/observability_analysis.h"
#include "obscal/observability/pose_sensor_systems.h"
#include "table1_cases.h"

namespace obscal::test {
namespace {

const Eigen::Vector3d kZero = Eigen::Vector3d::Zero();

// The source's constant-twist vector (D52, D54): n = (0, v, omega, 0, 1) for tau_cb, i.e.
// (0, -v, -omega, 0, 1) for tau_bc. It needs a constant WORLD velocity. For constant angular and
// linear velocity in the body frame (a helix, the usual reading of "v_k = v, omega_k = omega") it
// is not null; (0, 0, -omega, -v_b, 1) is.
TEST(SeedVectorsTest, ConstantVelocityVectorNeedsWorldFrameVelocity) {
  const Table1Nominal nominal;
  const Eigen::Vector3d omega_b = 0.4 * nominal.k_b;
  const Eigen::Vector3d v_b(0.5, 0.2, -0.3);
  const auto window = constantTwist(SE3(nominal.C0, nominal.r0), omega_b, v_b).sample(10.0, 101);
  const ObservabilitySystem system = buildGlobalPoseSystem(window, nominal.T_bc, 0.0, GlobalPoseNoise());
  const Eigen::Vector3d v_a0 = window.front().v_ba_a();
  EXPECT_GT(relativeResidual(system, nullA(kZero, -v_a0, -omega_b, kZero, 1.0)), 1e-3);
  EXPECT_LT(relativeResidual(system, nullA(kZero, kZero, -omega_b, -v_b, 1.0)), 1e-12);
}

// The source's time offset is tau_cb = -tau_bc (docs/derivations.md (D2)): its time components must be
// negated. Taken literally with the project's tau_bc, the constant-velocity vector (0, v, 0, 0, 1) (D57)
// is not null.
TEST(SeedVectorsTest, TimeComponentsAreForTauCb) {
  const Table1Nominal nominal;
  const Eigen::Vector3d v_a(0.6, -0.4, 0.25);
  const auto window = AnalyticMotion{fixedRotation(nominal.C0), constantVelocity(nominal.r0, v_a)}.sample(10.0, 101);
  const ObservabilitySystem system = buildGlobalPoseSystem(window, nominal.T_bc, 0.0, GlobalPoseNoise());
  EXPECT_GT(relativeResidual(system, nullA(kZero, v_a, kZero, kZero, 1.0)), 1e-3);
  EXPECT_LT(relativeResidual(system, nullA(kZero, v_a, kZero, kZero, -1.0)), 1e-12);
}

// Constant rotation (D55): the source's vector has (0, C, 0, -1, 0), its interpretation uses +1 for the
// extrinsic translation. The vector is right.
TEST(SeedVectorsTest, ConstantRotationExtrinsicComponentIsMinusOne) {
  const Table1Nominal nominal;
  const auto window = AnalyticMotion{fixedRotation(nominal.C0), wavyTranslation(nominal.r0)}.sample(10.0, 101);
  const ObservabilitySystem system = buildGlobalPoseSystem(window, nominal.T_bc, 0.0, GlobalPoseNoise());
  const Eigen::Vector3d u(0.3, -0.7, 0.2);
  EXPECT_LT(relativeResidual(system, nullA(kZero, nominal.C0.matrix() * u, kZero, -u, 0.0)), 1e-12);
  EXPECT_GT(relativeResidual(system, nullA(kZero, nominal.C0.matrix() * u, kZero, u, 0.0)), 1e-3);
}

}  // namespace
}  // namespace obscal::test
