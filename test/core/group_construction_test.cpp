// Construction, validation and representation of the individual groups.
#include <gtest/gtest.h>

#include "obscal/core/errors.h"
#include "obscal/core/se23.h"
#include "obscal/core/se3.h"
#include "obscal/core/so3.h"

namespace obscal {
namespace {

TEST(So3Test, RejectsNonOrthonormalMatrix) {
  Eigen::Matrix3d M = Eigen::Matrix3d::Identity();
  M(0, 1) = 1e-3;
  EXPECT_THROW(SO3::fromMatrix(M), InvalidGroupElement);
}

TEST(So3Test, RejectsReflection) {
  EXPECT_THROW(SO3::fromMatrix(Eigen::Vector3d(1, 1, -1).asDiagonal().toDenseMatrix()), InvalidGroupElement);
}

TEST(So3Test, RejectsNonFiniteMatrix) {
  Eigen::Matrix3d M = Eigen::Matrix3d::Identity();
  M(2, 2) = std::nan("");
  EXPECT_THROW(SO3::fromMatrix(M), InvalidGroupElement);
}

TEST(So3Test, RejectsNonUnitQuaternion) {
  EXPECT_THROW(SO3::fromQuaternion(Eigen::Quaterniond(1.01, 0, 0, 0)), InvalidGroupElement);
  EXPECT_THROW(SO3::fromQuaternion(Eigen::Quaterniond(0, 0, 0, 0)), InvalidGroupElement);
  EXPECT_THROW(SO3::fromQuaternion(Eigen::Quaterniond(std::nan(""), 0, 0, 0)), InvalidGroupElement);
}

TEST(So3Test, AcceptsNearlyOrthonormalMatrixAndReorthonormalises) {
  Eigen::Matrix3d M = SO3::Exp(Eigen::Vector3d(0.3, -0.2, 0.9)).matrix();
  M(0, 0) += 5e-7;
  const SO3 C = SO3::fromMatrix(M);
  EXPECT_LT((C.matrix().transpose() * C.matrix() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LT((C.matrix() - M).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(So3Test, QuaternionRoundTripUsesHamiltonConvention) {
  // A rotation of +90 deg about z maps x to y, in both representations.
  const Eigen::Quaterniond q(std::cos(M_PI / 4), 0, 0, std::sin(M_PI / 4));
  const SO3 C = SO3::fromQuaternion(q);
  EXPECT_LT((C.act(Eigen::Vector3d::UnitX()) - Eigen::Vector3d::UnitY()).norm(), 1e-15);
  EXPECT_LT((C.Log() - Eigen::Vector3d(0, 0, M_PI / 2)).norm(), 1e-15);
  EXPECT_TRUE(SO3::fromQuaternion(C.quaternion()).isApprox(C, 1e-15));
  // The representative has w >= 0 even when built from -q.
  const SO3 D = SO3::fromQuaternion(Eigen::Quaterniond(-q.coeffs()));
  EXPECT_GE(D.quaternion().w(), 0.0);
  EXPECT_TRUE(D.isApprox(C, 1e-15));
}

TEST(So3Test, LogOfExactHalfTurnHasAnglePi) {
  const Eigen::Vector3d axes[] = {Eigen::Vector3d::UnitX(), Eigen::Vector3d(1, 1, 1).normalized()};
  for (const Eigen::Vector3d& axis : axes) {
    const SO3 C = SO3::Exp(M_PI * axis);
    const Eigen::Vector3d phi = C.Log();
    EXPECT_NEAR(phi.norm(), M_PI, 1e-12);
    EXPECT_NEAR(std::abs(phi.normalized().dot(axis)), 1.0, 1e-12);
  }
}

TEST(Se3Test, RejectsBadBottomRowAndNonFiniteTranslation) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T(3, 0) = 0.5;
  EXPECT_THROW(SE3::fromMatrix(T), InvalidGroupElement);
  EXPECT_THROW(SE3(SO3(), Eigen::Vector3d(0, std::nan(""), 0)), InvalidArgument);
}

TEST(Se3Test, ActsOnPointsAsRotationThenTranslation) {
  const SE3 T(SO3::Exp(Eigen::Vector3d(0, 0, M_PI / 2)), Eigen::Vector3d(1, 2, 3));
  EXPECT_LT((T.act(Eigen::Vector3d::UnitX()) - Eigen::Vector3d(1, 3, 3)).norm(), 1e-15);
  EXPECT_LT((T.matrix() * Eigen::Vector4d(1, 0, 0, 1) - Eigen::Vector4d(1, 3, 3, 1)).norm(), 1e-15);
  EXPECT_TRUE(SE3::fromMatrix(T.matrix()).isApprox(T, 1e-15));
}

TEST(Se3Test, SplitPerturbationAddsPositionOffsetDirectly) {
  // The split form (docs/derivations.md (D8)): r = dr + Exp(dphi) rbar, not J_l(dphi) rho.
  const SE3 T(SO3::Exp(Eigen::Vector3d(0.1, 0.2, 0.3)), Eigen::Vector3d(4, 5, 6));
  SE3::Tangent d;
  d << 0, 0, 0, 0.5, -0.5, 1.0;
  EXPECT_LT((T.plus(d).translation() - (T.translation() + d.tail<3>())).norm(), 1e-15);
  EXPECT_TRUE(T.plus(d).rotation().isApprox(T.rotation(), 1e-15));
}

TEST(Se23Test, ComposesVelocityLikePosition) {
  const SE23 X(SO3::Exp(Eigen::Vector3d(0, 0, M_PI / 2)), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 0, 1));
  const SE23 Y(SO3(), Eigen::Vector3d(0, 2, 0), Eigen::Vector3d(3, 0, 0));
  const SE23 Z = X * Y;
  EXPECT_LT((Z.velocity() - Eigen::Vector3d(-1, 0, 0)).norm(), 1e-15);
  EXPECT_LT((Z.position() - Eigen::Vector3d(0, 3, 1)).norm(), 1e-15);
  EXPECT_LT((Z.matrix() - X.matrix() * Y.matrix()).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_TRUE(SE23::fromMatrix(Z.matrix()).isApprox(Z, 1e-15));
}

TEST(Se23Test, RejectsBadBottomRows) {
  SE23::Matrix M = SE23::Matrix::Identity();
  M(4, 3) = 1.0;
  EXPECT_THROW(SE23::fromMatrix(M), InvalidGroupElement);
}

}  // namespace
}  // namespace obscal
