#include "obscal/core/so3.h"

#include <cmath>
#include <sstream>

#include <Eigen/SVD>

#include "obscal/core/errors.h"
#include "obscal/core/skew.h"
#include "rotation_series.h"

namespace obscal {

SO3 SO3::fromMatrix(const Matrix& C, double tolerance) {
  if (!C.allFinite()) throw InvalidGroupElement("SO3::fromMatrix: matrix has a non-finite entry");
  const double orthonormality_error = (C.transpose() * C - Matrix::Identity()).cwiseAbs().maxCoeff();
  if (orthonormality_error > tolerance) {
    std::ostringstream msg;
    msg << "SO3::fromMatrix: matrix is not orthonormal (max |C^T C - I| = " << orthonormality_error
        << " > tolerance " << tolerance << ")";
    throw InvalidGroupElement(msg.str());
  }
  if (C.determinant() <= 0.0) throw InvalidGroupElement("SO3::fromMatrix: det(C) <= 0 (a reflection)");
  // Nearest rotation in the Frobenius norm: C = U S V^T -> U V^T.
  const Eigen::JacobiSVD<Matrix> svd(C, Eigen::ComputeFullU | Eigen::ComputeFullV);
  return SO3(svd.matrixU() * svd.matrixV().transpose());
}

SO3 SO3::fromQuaternion(const Eigen::Quaterniond& q, double tolerance) {
  if (!q.coeffs().allFinite()) throw InvalidGroupElement("SO3::fromQuaternion: quaternion has a non-finite entry");
  const double norm = q.norm();
  if (std::abs(norm - 1.0) > tolerance) {
    std::ostringstream msg;
    msg << "SO3::fromQuaternion: quaternion is not unit (|q| = " << norm << ", tolerance " << tolerance << ")";
    throw InvalidGroupElement(msg.str());
  }
  return SO3(q.normalized().toRotationMatrix());
}

Eigen::Quaterniond SO3::quaternion() const {
  Eigen::Quaterniond q(C_);
  q.normalize();
  if (q.w() < 0.0) q.coeffs() *= -1.0;
  return q;
}

SO3 SO3::compose(const SO3& other, Jacobian* J_out_this, Jacobian* J_out_other) const {
  // Left perturbations: Exp(d1) C1 C2 -> d_out = d1;  C1 Exp(d2) C2 = Exp(C1 d2) C1 C2 -> d_out = C1 d2.
  if (J_out_this) J_out_this->setIdentity();
  if (J_out_other) *J_out_other = C_;
  return SO3(C_ * other.C_);
}

SO3 SO3::inverse(Jacobian* J_out_this) const {
  // (Exp(d) C)^T = C^T Exp(-d) = Exp(-C^T d) C^T.
  if (J_out_this) *J_out_this = -C_.transpose();
  return SO3(C_.transpose());
}

Eigen::Vector3d SO3::act(const Eigen::Vector3d& p, Eigen::Matrix3d* J_out_this, Eigen::Matrix3d* J_out_p) const {
  const Eigen::Vector3d out = C_ * p;
  // Exp(d) C p ~ C p + d^x C p = C p - (C p)^x d.
  if (J_out_this) *J_out_this = -skew(out);
  if (J_out_p) *J_out_p = C_;
  return out;
}

SO3 SO3::Exp(const Tangent& phi) {
  // Rodrigues: C = I + sinc(t) phi^x + (1 - cos t)/t^2 phi^x^2.
  const double t = phi.norm();
  const Matrix P = skew(phi);
  return SO3(Matrix::Identity() + detail::sinc(t) * P + detail::oneMinusCosOverT2(t) * P * P);
}

SO3::Tangent SO3::Log() const {
  // Through the quaternion (Eigen's conversion uses Shepperd's method, stable everywhere), so that
  // rotations near pi, where the matrix formula's sin(t) denominator vanishes, keep full precision.
  const Eigen::Quaterniond q = quaternion();  // w >= 0, so the angle is in [0, pi]
  const Eigen::Vector3d v = q.vec();
  const double s = v.norm();
  const double w = q.w();
  if (s < 1e-8) {
    // phi = 2 atan2(s, w) v / s ~ (2/w)(1 - s^2/(3 w^2)) v, here w ~ 1.
    return (2.0 / w) * (1.0 - s * s / (3.0 * w * w)) * v;
  }
  return (2.0 * std::atan2(s, w) / s) * v;
}

SO3::Matrix SO3::hat(const Tangent& phi) { return skew(phi); }

SO3::Tangent SO3::vee(const Matrix& phi_hat) { return unskew(phi_hat); }

SO3::Jacobian SO3::leftJacobian(const Tangent& phi) {
  // J_l = I + (1 - cos t)/t^2 phi^x + (t - sin t)/t^3 phi^x^2.
  const double t = phi.norm();
  const Matrix P = skew(phi);
  return Matrix::Identity() + detail::oneMinusCosOverT2(t) * P + detail::tMinusSinOverT3(t) * P * P;
}

SO3::Jacobian SO3::leftJacobianInverse(const Tangent& phi) {
  // J_l^-1 = I - phi^x / 2 + (1/t^2 - cot(t/2)/(2t)) phi^x^2.
  const double t = phi.norm();
  const Matrix P = skew(phi);
  return Matrix::Identity() - 0.5 * P + detail::leftJacobianInverseCoefficient(t) * P * P;
}

SO3::Tangent SO3::minus(const SO3& Xbar) const { return SO3(C_ * Xbar.C_.transpose()).Log(); }

bool SO3::isApprox(const SO3& other, double tolerance) const {
  return (C_ - other.C_).cwiseAbs().maxCoeff() <= tolerance;
}

}  // namespace obscal
