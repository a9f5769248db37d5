// Ceres' own manifold invariants (ceres/manifold_test_utils.h) on the obscal manifolds, and their
// agreement with the group types' plus/minus.
#include "obscal/core/ceres_manifolds.h"

#include <random>

#include <ceres/manifold_test_utils.h>
#include <gtest/gtest.h>

#include "random_elements.h"

namespace obscal {
namespace {

// EXPECT_THAT_MANIFOLD_INVARIANTS_HOLD names these matchers unqualified.
using ceres::HasCorrectMinusJacobianAt;
using ceres::HasCorrectPlusJacobianAt;
using ceres::HasCorrectRightMultiplyByPlusJacobianAt;
using ceres::MinusPlusIsIdentityAt;
using ceres::MinusPlusJacobianIsIdentityAt;
using ceres::PlusMinusIsIdentityAt;
using ceres::Vector;
using ceres::XMinusXIsZeroAt;
using ceres::XPlusZeroIsXAt;

Vector parametersOf(const SO3& C) {
  Vector x(4);
  toParameters(C, x.data());
  return x;
}

Vector parametersOf(const SE3& T) {
  Vector x(7);
  toParameters(T, x.data());
  return x;
}

TEST(So3ManifoldTest, CeresInvariantsHold) {
  std::mt19937 rng(31);
  const So3Manifold manifold;
  for (double angle : {0.0, 1e-8, 0.5, 2.0, M_PI - 1e-6}) {
    for (int k = 0; k < 3; ++k) {
      const Vector x = parametersOf(SO3::Exp(test::tangentWithAngle<SO3>(rng, angle)));
      const Vector y = parametersOf(SO3::Exp(test::tangentWithAngle<SO3>(rng, 1.0)));
      const Vector delta = test::randomVector(rng, 3, 0.5);
      EXPECT_THAT_MANIFOLD_INVARIANTS_HOLD(manifold, x, delta, y, 1e-9);
    }
  }
}

TEST(Se3ManifoldTest, CeresInvariantsHold) {
  std::mt19937 rng(37);
  const Se3Manifold manifold;
  for (double angle : {0.0, 1e-8, 0.5, 2.0, M_PI - 1e-6}) {
    for (int k = 0; k < 3; ++k) {
      const Vector x = parametersOf(SE3::Exp(test::tangentWithAngle<SE3>(rng, angle)));
      const Vector y = parametersOf(SE3::Exp(test::tangentWithAngle<SE3>(rng, 1.0)));
      const Vector delta = test::randomVector(rng, 6, 0.5);
      EXPECT_THAT_MANIFOLD_INVARIANTS_HOLD(manifold, x, delta, y, 1e-9);
    }
  }
}

TEST(Se3ManifoldTest, PlusAndMinusAreTheGroupsLeftPerturbation) {
  std::mt19937 rng(41);
  const Se3Manifold manifold;
  const SE3 T = SE3::Exp(test::tangentWithAngle<SE3>(rng, 1.2));
  const SE3::Tangent delta = test::randomVector(rng, 6, 0.4);
  const Vector x = parametersOf(T);
  Vector x_plus(7);
  ASSERT_TRUE(manifold.Plus(x.data(), delta.data(), x_plus.data()));
  EXPECT_TRUE(se3FromParameters(x_plus.data()).isApprox(T.plus(delta), 1e-14));
  SE3::Tangent back;
  ASSERT_TRUE(manifold.Minus(x_plus.data(), x.data(), back.data()));
  EXPECT_LT((back - delta).norm(), 1e-12);
}

TEST(So3ManifoldTest, PlusIsTheGroupsLeftPerturbation) {
  std::mt19937 rng(43);
  const So3Manifold manifold;
  const SO3 C = SO3::Exp(test::tangentWithAngle<SO3>(rng, 2.5));
  const Eigen::Vector3d delta = test::randomVector(rng, 3, 0.4);
  const Vector x = parametersOf(C);
  Vector x_plus(4);
  ASSERT_TRUE(manifold.Plus(x.data(), delta.data(), x_plus.data()));
  EXPECT_TRUE(so3FromParameters(x_plus.data()).isApprox(C.plus(delta), 1e-14));
}

}  // namespace
}  // namespace obscal
