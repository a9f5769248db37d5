#include "obscal/core/se23.h"

#include "obscal/core/errors.h"
#include "obscal/core/skew.h"
#include "rotation_series.h"

namespace obscal {

SE23::SE23(const SO3& C, const Eigen::Vector3d& v, const Eigen::Vector3d& r) : C_(C), v_(v), r_(r) {
  if (!v.allFinite()) throw InvalidArgument("SE23: velocity has a non-finite entry");
  if (!r.allFinite()) throw InvalidArgument("SE23: position has a non-finite entry");
}

SE23 SE23::fromMatrix(const Matrix& X, double tolerance) {
  if (!X.allFinite()) throw InvalidGroupElement("SE23::fromMatrix: matrix has a non-finite entry");
  Eigen::Matrix<double, 2, 5> bottom_expected;
  bottom_expected << 0, 0, 0, 1, 0, 0, 0, 0, 0, 1;
  if ((X.bottomRows<2>() - bottom_expected).cwiseAbs().maxCoeff() > tolerance) {
    throw InvalidGroupElement("SE23::fromMatrix: bottom rows are not [0 0 0 1 0; 0 0 0 0 1]");
  }
  return SE23(SO3::fromMatrix(X.topLeftCorner<3, 3>(), tolerance), X.block<3, 1>(0, 3), X.block<3, 1>(0, 4));
}

SE23::Matrix SE23::matrix() const {
  Matrix X = Matrix::Identity();
  X.topLeftCorner<3, 3>() = C_.matrix();
  X.block<3, 1>(0, 3) = v_;
  X.block<3, 1>(0, 4) = r_;
  return X;
}

SE23 SE23::compose(const SE23& other, Jacobian* J_out_this, Jacobian* J_out_other) const {
  if (J_out_this) J_out_this->setIdentity();
  if (J_out_other) *J_out_other = Adjoint();
  return SE23(C_ * other.C_, v_ + C_.matrix() * other.v_, r_ + C_.matrix() * other.r_);
}

SE23 SE23::inverse(Jacobian* J_out_this) const {
  const Eigen::Matrix3d Ct = C_.matrix().transpose();
  const SE23 inv(C_.inverse(), -(Ct * v_), -(Ct * r_));
  if (J_out_this) *J_out_this = -inv.Adjoint();
  return inv;
}

Eigen::Vector3d SE23::act(const Eigen::Vector3d& p, Eigen::Matrix<double, 3, 9>* J_out_this,
                          Eigen::Matrix3d* J_out_p) const {
  const Eigen::Vector3d out = C_.matrix() * p + r_;
  if (J_out_this) {
    J_out_this->setZero();
    J_out_this->leftCols<3>() = -skew(out);
    J_out_this->rightCols<3>().setIdentity();
  }
  if (J_out_p) *J_out_p = C_.matrix();
  return out;
}

SE23 SE23::Exp(const Tangent& xi) {
  const Eigen::Vector3d phi = xi.head<3>();
  const Eigen::Matrix3d J = SO3::leftJacobian(phi);
  return SE23(SO3::Exp(phi), J * xi.segment<3>(3), J * xi.tail<3>());
}

SE23::Tangent SE23::Log() const {
  const Eigen::Vector3d phi = C_.Log();
  const Eigen::Matrix3d Jinv = SO3::leftJacobianInverse(phi);
  Tangent xi;
  xi << phi, Jinv * v_, Jinv * r_;
  return xi;
}

SE23::Matrix SE23::hat(const Tangent& xi) {
  Matrix m = Matrix::Zero();
  m.topLeftCorner<3, 3>() = skew(xi.head<3>());
  m.block<3, 1>(0, 3) = xi.segment<3>(3);
  m.block<3, 1>(0, 4) = xi.tail<3>();
  return m;
}

SE23::Tangent SE23::vee(const Matrix& xi_hat) {
  Tangent xi;
  xi << unskew(xi_hat.topLeftCorner<3, 3>()), xi_hat.block<3, 1>(0, 3), xi_hat.block<3, 1>(0, 4);
  return xi;
}

SE23::Jacobian SE23::Adjoint() const {
  const Eigen::Matrix3d& C = C_.matrix();
  Jacobian A = Jacobian::Zero();
  A.block<3, 3>(0, 0) = C;
  A.block<3, 3>(3, 0) = skew(v_) * C;
  A.block<3, 3>(3, 3) = C;
  A.block<3, 3>(6, 0) = skew(r_) * C;
  A.block<3, 3>(6, 6) = C;
  return A;
}

SE23::Jacobian SE23::leftJacobian(const Tangent& xi) {
  const Eigen::Vector3d phi = xi.head<3>();
  const Eigen::Matrix3d J = SO3::leftJacobian(phi);
  Jacobian out = Jacobian::Zero();
  out.block<3, 3>(0, 0) = J;
  out.block<3, 3>(3, 0) = detail::leftJacobianQ(xi.segment<3>(3), phi);
  out.block<3, 3>(3, 3) = J;
  out.block<3, 3>(6, 0) = detail::leftJacobianQ(xi.tail<3>(), phi);
  out.block<3, 3>(6, 6) = J;
  return out;
}

SE23::Jacobian SE23::leftJacobianInverse(const Tangent& xi) {
  const Eigen::Vector3d phi = xi.head<3>();
  const Eigen::Matrix3d Jinv = SO3::leftJacobianInverse(phi);
  Jacobian out = Jacobian::Zero();
  out.block<3, 3>(0, 0) = Jinv;
  out.block<3, 3>(3, 0) = -Jinv * detail::leftJacobianQ(xi.segment<3>(3), phi) * Jinv;
  out.block<3, 3>(3, 3) = Jinv;
  out.block<3, 3>(6, 0) = -Jinv * detail::leftJacobianQ(xi.tail<3>(), phi) * Jinv;
  out.block<3, 3>(6, 6) = Jinv;
  return out;
}

SE23 SE23::plus(const Tangent& delta) const {
  const SO3 dC = SO3::Exp(delta.head<3>());
  return SE23(dC * C_, delta.segment<3>(3) + dC.matrix() * v_, delta.tail<3>() + dC.matrix() * r_);
}

SE23::Tangent SE23::minus(const SE23& Xbar) const {
  const SO3 dC = C_ * Xbar.C_.inverse();
  Tangent delta;
  delta << dC.Log(), v_ - dC.matrix() * Xbar.v_, r_ - dC.matrix() * Xbar.r_;
  return delta;
}

bool SE23::isApprox(const SE23& other, double tolerance) const {
  return C_.isApprox(other.C_, tolerance) && (v_ - other.v_).cwiseAbs().maxCoeff() <= tolerance &&
         (r_ - other.r_).cwiseAbs().maxCoeff() <= tolerance;
}

}  // namespace obscal
