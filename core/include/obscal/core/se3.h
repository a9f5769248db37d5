// SE(3): rigid-body poses T = (C, r), acting on points as T p = C p + r.
//
// Contract
//   Holds a valid SO3 and a finite translation. fromMatrix validates the rotation block, the
//   translation and the bottom row [0 0 0 1], throwing InvalidGroupElement otherwise.
//
// Notation (docs/conventions.md): T_ab = (C_ab, r_a^{ba}) maps points in b to points in a.
//   Tangent ordering is rotation first: xi = (phi, rho).
//   Exp(xi) = (Exp(phi), J_l(phi) rho) is the group exponential.
//   The project's left perturbation is the split form (docs/derivations.md (D8)):
//     T = dT Tbar with dT = (Exp(dphi), dr), i.e.  C = Exp(dphi) Cbar,  r = dr + Exp(dphi) rbar.
//   It agrees with Exp(dxi) Tbar to first order but keeps dr a plain position offset.
//   plus/minus implement it exactly; every Jacobian below (J_out_in) is with respect to it.
//
// Identities the tests check: Exp(Log(T)) = T; Exp(Ad_T xi) = T Exp(xi) T^-1;
//   J_l(xi) J_l^-1(xi) = I; J_l(xi) = Ad(Exp(xi)) J_r(xi); plus/minus round trip.
//
// Memory layout: an SO3 (Matrix3d) followed by an Eigen::Vector3d.
#pragma once

#include <Eigen/Core>

#include "obscal/core/so3.h"

namespace obscal {

class SE3 {
 public:
  static constexpr int kDof = 6;
  using Tangent = Eigen::Matrix<double, 6, 1>;
  using Jacobian = Eigen::Matrix<double, 6, 6>;
  using Matrix = Eigen::Matrix4d;

  SE3() : C_(), r_(Eigen::Vector3d::Zero()) {}
  // Throws InvalidArgument if r is not finite.
  SE3(const SO3& C, const Eigen::Vector3d& r);

  static SE3 Identity() { return SE3(); }
  static SE3 fromMatrix(const Matrix& T, double tolerance = SO3::kOrthonormalTolerance);

  const SO3& rotation() const { return C_; }
  const Eigen::Vector3d& translation() const { return r_; }
  Matrix matrix() const;

  // J_out_this = I (split left perturbation passes through a left factor);
  // J_out_other = Ad(this) = [[C, 0], [r^x C, C]].
  SE3 compose(const SE3& other, Jacobian* J_out_this = nullptr, Jacobian* J_out_other = nullptr) const;
  SE3 operator*(const SE3& other) const { return compose(other); }
  // J_out_this = -Ad(this^-1).
  SE3 inverse(Jacobian* J_out_this = nullptr) const;
  // C p + r. J_out_this = [-(C p + r)^x, I], J_out_p = C.
  Eigen::Vector3d act(const Eigen::Vector3d& p, Eigen::Matrix<double, 3, 6>* J_out_this = nullptr,
                      Eigen::Matrix3d* J_out_p = nullptr) const;

  static SE3 Exp(const Tangent& xi);
  Tangent Log() const;
  static Matrix hat(const Tangent& xi);
  static Tangent vee(const Matrix& xi_hat);
  // [[C, 0], [r^x C, C]] in (phi, rho) ordering.
  Jacobian Adjoint() const;

  static Jacobian leftJacobian(const Tangent& xi);
  static Jacobian leftJacobianInverse(const Tangent& xi);
  static Jacobian rightJacobian(const Tangent& xi) { return leftJacobian(-xi); }
  static Jacobian rightJacobianInverse(const Tangent& xi) { return leftJacobianInverse(-xi); }

  // Split left perturbation: (Exp(dphi) C, dr + Exp(dphi) r).
  SE3 plus(const Tangent& delta) const;
  // Inverse of plus: (Log(C Cbar^T), r - C Cbar^T rbar), so Xbar.plus(minus(Xbar)) == *this.
  Tangent minus(const SE3& Xbar) const;

  bool isApprox(const SE3& other, double tolerance) const;

 private:
  SO3 C_;
  Eigen::Vector3d r_;
};

}  // namespace obscal
