// One typed property suite that SO3, SE3 and SE23 all pass, in every regime of
// support/random_elements.h (identity, near identity, random, within 1e-6 of a rotation of pi).
#include <random>

#include <gtest/gtest.h>
#include <unsupported/Eigen/MatrixFunctions>

#include "numerical_jacobian.h"
#include "obscal/core/se23.h"
#include "obscal/core/se3.h"
#include "obscal/core/so3.h"
#include "random_elements.h"

namespace obscal {
namespace {

using test::centralDifferenceJacobian;

template <typename G>
class LieGroupTest : public ::testing::Test {
 protected:
  using Tangent = typename G::Tangent;
  using Jacobian = typename G::Jacobian;

  // Calls check(name, xi, X = Exp(xi)) for several samples in every regime, with a fixed seed.
  template <typename Check>
  void forEachSample(Check check) {
    std::mt19937 rng(20261213);
    for (const auto& regime : test::regimes(rng)) {
      for (int k = 0; k < 3; ++k) {
        const Tangent xi = test::tangentWithAngle<G>(rng, regime.angle);
        SCOPED_TRACE(regime.name + " sample " + std::to_string(k));
        check(regime, xi, G::Exp(xi));
      }
    }
  }

  Tangent randomTangent(std::mt19937& rng, double scale) {
    return test::randomVector(rng, G::kDof, scale);
  }
};

using Groups = ::testing::Types<SO3, SE3, SE23>;
TYPED_TEST_SUITE(LieGroupTest, Groups);

TYPED_TEST(LieGroupTest, ExpMatchesMatrixExponentialOfHat) {
  this->forEachSample([](const test::Regime&, const auto& xi, const TypeParam& X) {
    const typename TypeParam::Matrix expm = TypeParam::hat(xi).exp();
    EXPECT_LT((X.matrix() - expm).cwiseAbs().maxCoeff(), 1e-9);
  });
}

TYPED_TEST(LieGroupTest, HatVeeRoundTrip) {
  this->forEachSample([](const test::Regime&, const auto& xi, const TypeParam&) {
    EXPECT_LT((TypeParam::vee(TypeParam::hat(xi)) - xi).cwiseAbs().maxCoeff(), 1e-15);
  });
}

TYPED_TEST(LieGroupTest, ExpLogRoundTrip) {
  this->forEachSample([](const test::Regime& regime, const auto& xi, const TypeParam& X) {
    EXPECT_TRUE(TypeParam::Exp(X.Log()).isApprox(X, 1e-9));
    if (regime.angle < M_PI) {
      EXPECT_LT((X.Log() - xi).cwiseAbs().maxCoeff(), 1e-8 * std::max(1.0, xi.norm()));
    }
  });
}

TYPED_TEST(LieGroupTest, ComposeWithInverseIsIdentity) {
  this->forEachSample([](const test::Regime&, const auto&, const TypeParam& X) {
    EXPECT_TRUE((X * X.inverse()).isApprox(TypeParam::Identity(), 1e-12));
    EXPECT_TRUE((X.inverse() * X).isApprox(TypeParam::Identity(), 1e-12));
  });
}

TYPED_TEST(LieGroupTest, ComposeIsAssociative) {
  std::mt19937 rng(7);
  this->forEachSample([&](const test::Regime&, const auto&, const TypeParam& X) {
    const TypeParam Y = TypeParam::Exp(this->randomTangent(rng, 1.0));
    const TypeParam Z = TypeParam::Exp(this->randomTangent(rng, 1.0));
    EXPECT_TRUE(((X * Y) * Z).isApprox(X * (Y * Z), 1e-12));
    EXPECT_LT(((X * Y).matrix() - X.matrix() * Y.matrix()).cwiseAbs().maxCoeff(), 1e-12);
  });
}

TYPED_TEST(LieGroupTest, AdjointIdentity) {
  // Exp(Ad_X xi) = X Exp(xi) X^-1.
  std::mt19937 rng(11);
  this->forEachSample([&](const test::Regime&, const auto&, const TypeParam& X) {
    const typename TypeParam::Tangent xi = this->randomTangent(rng, 0.7);
    EXPECT_TRUE(TypeParam::Exp(X.Adjoint() * xi).isApprox(X * TypeParam::Exp(xi) * X.inverse(), 1e-10));
  });
}

TYPED_TEST(LieGroupTest, JacobiansTimesInversesAreIdentity) {
  using Identity = typename TestFixture::Jacobian;
  this->forEachSample([](const test::Regime&, const auto& xi, const TypeParam&) {
    EXPECT_LT((TypeParam::leftJacobian(xi) * TypeParam::leftJacobianInverse(xi) - Identity::Identity())
                  .cwiseAbs()
                  .maxCoeff(),
              1e-9);
    EXPECT_LT((TypeParam::rightJacobian(xi) * TypeParam::rightJacobianInverse(xi) - Identity::Identity())
                  .cwiseAbs()
                  .maxCoeff(),
              1e-9);
  });
}

TYPED_TEST(LieGroupTest, LeftAndRightJacobiansAreRelatedByAdjoint) {
  // J_l(xi) = Ad(Exp(xi)) J_r(xi).
  this->forEachSample([](const test::Regime&, const auto& xi, const TypeParam& X) {
    EXPECT_LT((TypeParam::leftJacobian(xi) - X.Adjoint() * TypeParam::rightJacobian(xi)).cwiseAbs().maxCoeff(), 1e-9);
  });
}

TYPED_TEST(LieGroupTest, LeftJacobianIsDerivativeOfExpInExponentialCoordinates) {
  // Exp(xi + d) = Exp(J_l(xi) d) Exp(xi) to first order: differentiate Log(Exp(xi + d) Exp(xi)^-1).
  this->forEachSample([](const test::Regime&, const auto& xi, const TypeParam& X) {
    using V = typename TestFixture::Tangent;
    const auto f = [&](const V& v) -> V { return (TypeParam::Exp(v) * X.inverse()).Log(); };
    EXPECT_JACOBIAN_NEAR(TypeParam::leftJacobian(xi), centralDifferenceJacobian(f, xi), 1e-6);
  });
}

TYPED_TEST(LieGroupTest, RightJacobianIsDerivativeOfExpInExponentialCoordinates) {
  // Exp(xi + d) = Exp(xi) Exp(J_r(xi) d) to first order.
  this->forEachSample([](const test::Regime&, const auto& xi, const TypeParam& X) {
    using V = typename TestFixture::Tangent;
    const auto f = [&](const V& v) -> V { return (X.inverse() * TypeParam::Exp(v)).Log(); };
    EXPECT_JACOBIAN_NEAR(TypeParam::rightJacobian(xi), centralDifferenceJacobian(f, xi), 1e-6);
  });
}

TYPED_TEST(LieGroupTest, PlusMinusRoundTrip) {
  std::mt19937 rng(13);
  this->forEachSample([&](const test::Regime&, const auto&, const TypeParam& X) {
    const typename TypeParam::Tangent d = this->randomTangent(rng, 0.5);
    EXPECT_LT((X.plus(d).minus(X) - d).cwiseAbs().maxCoeff(), 1e-12);
    const TypeParam Y = TypeParam::Exp(this->randomTangent(rng, 1.0));
    EXPECT_TRUE(X.plus(Y.minus(X)).isApprox(Y, 1e-12));
  });
}

TYPED_TEST(LieGroupTest, PlusIsALeftPerturbationThatAgreesWithExpToFirstOrder) {
  // plus(d) = Exp(d) X + O(|d|^2): halving d must quarter the gap.
  std::mt19937 rng(17);
  this->forEachSample([&](const test::Regime&, const auto&, const TypeParam& X) {
    const typename TypeParam::Tangent d = this->randomTangent(rng, 1e-3);
    const auto gap = [&](double s) { return (X.plus(s * d).minus(TypeParam::Exp(s * d) * X)).norm(); };
    EXPECT_LT(gap(0.5), 0.3 * gap(1.0) + 1e-15);
    // The rotation block is exactly the SO(3) left perturbation.
    EXPECT_LT((X.plus(d).minus(X).template head<3>() - d.template head<3>()).norm(), 1e-14);
  });
}

TYPED_TEST(LieGroupTest, ComposeJacobiansMatchCentralDifferences) {
  std::mt19937 rng(19);
  this->forEachSample([&](const test::Regime&, const auto&, const TypeParam& X) {
    const TypeParam Y = TypeParam::Exp(this->randomTangent(rng, 1.5));
    typename TypeParam::Jacobian J_out_X, J_out_Y;
    X.compose(Y, &J_out_X, &J_out_Y);
    EXPECT_JACOBIAN_NEAR(J_out_X, centralDifferenceJacobian([&](const TypeParam& A) { return A * Y; }, X), 1e-6);
    EXPECT_JACOBIAN_NEAR(J_out_Y, centralDifferenceJacobian([&](const TypeParam& B) { return X * B; }, Y), 1e-6);
  });
}

TYPED_TEST(LieGroupTest, InverseJacobianMatchesCentralDifferences) {
  this->forEachSample([](const test::Regime&, const auto&, const TypeParam& X) {
    typename TypeParam::Jacobian J_out_X;
    X.inverse(&J_out_X);
    EXPECT_JACOBIAN_NEAR(J_out_X, centralDifferenceJacobian([](const TypeParam& A) { return A.inverse(); }, X), 1e-6);
  });
}

TYPED_TEST(LieGroupTest, ActionJacobiansMatchCentralDifferences) {
  std::mt19937 rng(23);
  this->forEachSample([&](const test::Regime&, const auto&, const TypeParam& X) {
    const Eigen::Vector3d p = test::randomVector(rng, 3, 3.0);
    Eigen::Matrix<double, 3, TypeParam::kDof> J_out_X;
    Eigen::Matrix3d J_out_p;
    X.act(p, &J_out_X, &J_out_p);
    EXPECT_JACOBIAN_NEAR(J_out_X, centralDifferenceJacobian([&](const TypeParam& A) { return A.act(p); }, X), 1e-6);
    EXPECT_JACOBIAN_NEAR(J_out_p,
                         centralDifferenceJacobian([&](const Eigen::Vector3d& q) { return X.act(q); }, p), 1e-6);
  });
}

}  // namespace
}  // namespace obscal
