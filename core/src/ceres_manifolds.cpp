#include "obscal/core/ceres_manifolds.h"

#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "obscal/core/skew.h"

namespace obscal {
namespace {

using RowMajor43 = Eigen::Matrix<double, 4, 3, Eigen::RowMajor>;
using RowMajor34 = Eigen::Matrix<double, 3, 4, Eigen::RowMajor>;

Eigen::Quaterniond quaternionAt(const double* q_xyzw) { return Eigen::Quaterniond(q_xyzw[3], q_xyzw[0], q_xyzw[1], q_xyzw[2]); }

// d(Exp(dphi) (x) q)/d dphi at 0, rows (x, y, z, w):  [w I - v^x ; -v^T] / 2  with q = (v, w).
RowMajor43 quaternionPlusJacobian(const Eigen::Quaterniond& q) {
  RowMajor43 J;
  J.topRows<3>() = 0.5 * (q.w() * Eigen::Matrix3d::Identity() - skew(q.vec()));
  J.bottomRows<1>() = -0.5 * q.vec().transpose();
  return J;
}

// d Log(p (x) q^*)/dp at p = q: 2 [w I + v^x, -v]. A left inverse of quaternionPlusJacobian(q)
// for unit q: (w I + v^x)(w I - v^x) + v v^T = I.
RowMajor34 quaternionMinusJacobian(const Eigen::Quaterniond& q) {
  RowMajor34 J;
  J.leftCols<3>() = 2.0 * (q.w() * Eigen::Matrix3d::Identity() + skew(q.vec()));
  J.rightCols<1>() = -2.0 * q.vec();
  return J;
}

// Exp(dphi) (x) q as quaternions, so that the sign (hemisphere) of the stored q is preserved, as
// Ceres' invariant PlusMinusIsIdentity compares ambient vectors.
Eigen::Quaterniond leftPlus(const Eigen::Quaterniond& q, const Eigen::Vector3d& dphi) {
  const double half_angle = 0.5 * dphi.norm();
  const double sinc_half = half_angle < 1e-8 ? 1.0 - half_angle * half_angle / 6.0 : std::sin(half_angle) / half_angle;
  Eigen::Quaterniond dq;
  dq.w() = std::cos(half_angle);
  dq.vec() = 0.5 * sinc_half * dphi;
  return (dq * q).normalized();
}

// The tangent from q_x to q_y on the quaternion sphere: Log of q_y (x) q_x^* WITHOUT folding it into
// the w >= 0 hemisphere, so its angle lies in [0, 2 pi) and Plus(x, Minus(y, x)) returns y itself,
// not -y (Ceres' invariant PlusMinusIsIdentity compares ambient vectors). Near y = x it equals
// SO3::minus.
Eigen::Vector3d quaternionMinus(const Eigen::Quaterniond& q_y, const Eigen::Quaterniond& q_x) {
  const Eigen::Quaterniond dq = q_y * q_x.conjugate();
  const double s = dq.vec().norm();
  if (s < 1e-8) return (2.0 / dq.w()) * dq.vec();
  return (2.0 * std::atan2(s, dq.w()) / s) * dq.vec();
}

}  // namespace

void toParameters(const SO3& C, double* q_xyzw) {
  Eigen::Map<Eigen::Vector4d>{q_xyzw} = C.quaternion().coeffs();
}

void toParameters(const SE3& T, double* q_xyzw_r) {
  toParameters(T.rotation(), q_xyzw_r);
  Eigen::Map<Eigen::Vector3d>{q_xyzw_r + 4} = T.translation();
}

SO3 so3FromParameters(const double* q_xyzw) {
  return SO3::fromQuaternion(quaternionAt(q_xyzw).normalized());
}

SE3 se3FromParameters(const double* q_xyzw_r) {
  return SE3(so3FromParameters(q_xyzw_r), Eigen::Map<const Eigen::Vector3d>(q_xyzw_r + 4));
}

bool So3Manifold::Plus(const double* x, const double* delta, double* x_plus_delta) const {
  Eigen::Map<Eigen::Vector4d>{x_plus_delta} =
      leftPlus(quaternionAt(x).normalized(), Eigen::Map<const Eigen::Vector3d>(delta)).coeffs();
  return true;
}

bool So3Manifold::PlusJacobian(const double* x, double* jacobian) const {
  Eigen::Map<RowMajor43>{jacobian} = quaternionPlusJacobian(quaternionAt(x).normalized());
  return true;
}

bool So3Manifold::Minus(const double* y, const double* x, double* y_minus_x) const {
  Eigen::Map<Eigen::Vector3d>{y_minus_x} = quaternionMinus(quaternionAt(y).normalized(), quaternionAt(x).normalized());
  return true;
}

bool So3Manifold::MinusJacobian(const double* x, double* jacobian) const {
  Eigen::Map<RowMajor34>{jacobian} = quaternionMinusJacobian(quaternionAt(x).normalized());
  return true;
}

bool Se3Manifold::Plus(const double* x, const double* delta, double* x_plus_delta) const {
  // (Exp(dphi) C, dr + Exp(dphi) r), as SE3::plus.
  const Eigen::Map<const Eigen::Vector3d> dphi(delta);
  const Eigen::Map<const Eigen::Vector3d> dr(delta + 3);
  const Eigen::Map<const Eigen::Vector3d> r(x + 4);
  Eigen::Map<Eigen::Vector4d>{x_plus_delta} = leftPlus(quaternionAt(x).normalized(), dphi).coeffs();
  Eigen::Map<Eigen::Vector3d>{x_plus_delta + 4} = dr + SO3::Exp(dphi).matrix() * r;
  return true;
}

bool Se3Manifold::PlusJacobian(const double* x, double* jacobian) const {
  // Rows (q, r), columns (dphi, dr): [[dq/dphi, 0], [-r^x, I]].
  Eigen::Map<Eigen::Matrix<double, 7, 6, Eigen::RowMajor>> J(jacobian);
  J.setZero();
  J.topLeftCorner<4, 3>() = quaternionPlusJacobian(quaternionAt(x).normalized());
  const Eigen::Map<const Eigen::Vector3d> r(x + 4);
  J.bottomLeftCorner<3, 3>() = -skew(r);
  J.bottomRightCorner<3, 3>().setIdentity();
  return true;
}

bool Se3Manifold::Minus(const double* y, const double* x, double* y_minus_x) const {
  // As SE3::minus, with the rotation part from quaternionMinus.
  const Eigen::Vector3d dphi = quaternionMinus(quaternionAt(y).normalized(), quaternionAt(x).normalized());
  Eigen::Map<Eigen::Vector3d>{y_minus_x} = dphi;
  Eigen::Map<Eigen::Vector3d>{y_minus_x + 3} =
      Eigen::Map<const Eigen::Vector3d>(y + 4) - SO3::Exp(dphi).matrix() * Eigen::Map<const Eigen::Vector3d>(x + 4);
  return true;
}

bool Se3Manifold::MinusJacobian(const double* x, double* jacobian) const {
  // dphi = Log(C_y C_x^T) depends on q_y only; dr = r_y - Exp(dphi) r_x ~ r_y - r_x + r_x^x dphi.
  Eigen::Map<Eigen::Matrix<double, 6, 7, Eigen::RowMajor>> J(jacobian);
  J.setZero();
  const RowMajor34 Jq = quaternionMinusJacobian(quaternionAt(x).normalized());
  const Eigen::Map<const Eigen::Vector3d> r(x + 4);
  J.topLeftCorner<3, 4>() = Jq;
  J.bottomLeftCorner<3, 4>() = skew(r) * Jq;
  J.bottomRightCorner<3, 3>().setIdentity();
  return true;
}

}  // namespace obscal
