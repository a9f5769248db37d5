#include "obscal/core/se3.h"

#include "obscal/core/errors.h"
#include "obscal/core/skew.h"
#include "rotation_series.h"

namespace obscal {

SE3::SE3(const SO3& C, const Eigen::Vector3d& r) : C_(C), r_(r) {
  if (!r.allFinite()) throw InvalidArgument("SE3: translation has a non-finite entry");
}

SE3 SE3::fromMatrix(const Matrix& T, double tolerance) {
  if (!T.allFinite()) throw InvalidGroupElement("SE3::fromMatrix: matrix has a non-finite entry");
  if ((T.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > tolerance) {
    throw InvalidGroupElement("SE3::fromMatrix: bottom row is not [0 0 0 1]");
  }
  return SE3(SO3::fromMatrix(T.topLeftCorner<3, 3>(), tolerance), T.topRightCorner<3, 1>());
}

SE3::Matrix SE3::matrix() const {
  Matrix T = Matrix::Identity();
  T.topLeftCorner<3, 3>() = C_.matrix();
  T.topRightCorner<3, 1>() = r_;
  return T;
}

SE3 SE3::compose(const SE3& other, Jacobian* J_out_this, Jacobian* J_out_other) const {
  if (J_out_this) J_out_this->setIdentity();
  if (J_out_other) *J_out_other = Adjoint();
  return SE3(C_ * other.C_, r_ + C_.matrix() * other.r_);
}

SE3 SE3::inverse(Jacobian* J_out_this) const {
  const SE3 inv(C_.inverse(), -(C_.matrix().transpose() * r_));
  if (J_out_this) *J_out_this = -inv.Adjoint();
  return inv;
}

Eigen::Vector3d SE3::act(const Eigen::Vector3d& p, Eigen::Matrix<double, 3, 6>* J_out_this,
                         Eigen::Matrix3d* J_out_p) const {
  const Eigen::Vector3d out = C_.matrix() * p + r_;
  // dr + Exp(d)(C p + r) ~ out + dr - out^x d.
  if (J_out_this) {
    J_out_this->leftCols<3>() = -skew(out);
    J_out_this->rightCols<3>().setIdentity();
  }
  if (J_out_p) *J_out_p = C_.matrix();
  return out;
}

SE3 SE3::Exp(const Tangent& xi) {
  const Eigen::Vector3d phi = xi.head<3>();
  return SE3(SO3::Exp(phi), SO3::leftJacobian(phi) * xi.tail<3>());
}

SE3::Tangent SE3::Log() const {
  Tangent xi;
  const Eigen::Vector3d phi = C_.Log();
  xi << phi, SO3::leftJacobianInverse(phi) * r_;
  return xi;
}

SE3::Matrix SE3::hat(const Tangent& xi) {
  Matrix m = Matrix::Zero();
  m.topLeftCorner<3, 3>() = skew(xi.head<3>());
  m.topRightCorner<3, 1>() = xi.tail<3>();
  return m;
}

SE3::Tangent SE3::vee(const Matrix& xi_hat) {
  Tangent xi;
  xi << unskew(xi_hat.topLeftCorner<3, 3>()), xi_hat.topRightCorner<3, 1>();
  return xi;
}

SE3::Jacobian SE3::Adjoint() const {
  Jacobian A = Jacobian::Zero();
  A.topLeftCorner<3, 3>() = C_.matrix();
  A.bottomLeftCorner<3, 3>() = skew(r_) * C_.matrix();
  A.bottomRightCorner<3, 3>() = C_.matrix();
  return A;
}

SE3::Jacobian SE3::leftJacobian(const Tangent& xi) {
  const Eigen::Vector3d phi = xi.head<3>();
  const Eigen::Matrix3d J = SO3::leftJacobian(phi);
  Jacobian out = Jacobian::Zero();
  out.topLeftCorner<3, 3>() = J;
  out.bottomLeftCorner<3, 3>() = detail::leftJacobianQ(xi.tail<3>(), phi);
  out.bottomRightCorner<3, 3>() = J;
  return out;
}

SE3::Jacobian SE3::leftJacobianInverse(const Tangent& xi) {
  // Block inverse of [[J, 0], [Q, J]]: [[J^-1, 0], [-J^-1 Q J^-1, J^-1]].
  const Eigen::Vector3d phi = xi.head<3>();
  const Eigen::Matrix3d Jinv = SO3::leftJacobianInverse(phi);
  Jacobian out = Jacobian::Zero();
  out.topLeftCorner<3, 3>() = Jinv;
  out.bottomLeftCorner<3, 3>() = -Jinv * detail::leftJacobianQ(xi.tail<3>(), phi) * Jinv;
  out.bottomRightCorner<3, 3>() = Jinv;
  return out;
}

SE3 SE3::plus(const Tangent& delta) const {
  const SO3 dC = SO3::Exp(delta.head<3>());
  return SE3(dC * C_, delta.tail<3>() + dC.matrix() * r_);
}

SE3::Tangent SE3::minus(const SE3& Xbar) const {
  const SO3 dC = C_ * Xbar.C_.inverse();
  Tangent delta;
  delta << dC.Log(), r_ - dC.matrix() * Xbar.r_;
  return delta;
}

bool SE3::isApprox(const SE3& other, double tolerance) const {
  return C_.isApprox(other.C_, tolerance) && (r_ - other.r_).cwiseAbs().maxCoeff() <= tolerance;
}

}  // namespace obscal
