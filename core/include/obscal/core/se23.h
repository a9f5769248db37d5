// SE2(3): extended poses X = (C, v, r) of the IMU kinematics (docs/derivations.md (D10), (D13)).
//
// Contract
//   Holds a valid SO3 and finite velocity and position. fromMatrix validates the 5x5 matrix
//   [[C, v, r], [0, 1, 0], [0, 0, 1]].
//
// Notation: X_ab = (C_ab, v_a^{ba}, r_a^{ba}). Tangent ordering is (phi, nu, rho): rotation, velocity,
//   position. Exp(xi) = (Exp(phi), J_l(phi) nu, J_l(phi) rho).
//   Project left perturbation (docs/derivations.md (D10)), exact in plus/minus:
//     C = Exp(dphi) Cbar,  v = dv + Exp(dphi) vbar,  r = dr + Exp(dphi) rbar.
//   Every Jacobian below is with respect to it.
//
// Memory layout: an SO3 (Matrix3d), then v and r as Eigen::Vector3d.
#pragma once

#include <Eigen/Core>

#include "obscal/core/so3.h"

namespace obscal {

class SE23 {
 public:
  static constexpr int kDof = 9;
  using Tangent = Eigen::Matrix<double, 9, 1>;
  using Jacobian = Eigen::Matrix<double, 9, 9>;
  using Matrix = Eigen::Matrix<double, 5, 5>;

  SE23() : C_(), v_(Eigen::Vector3d::Zero()), r_(Eigen::Vector3d::Zero()) {}
  // Throws InvalidArgument if v or r is not finite.
  SE23(const SO3& C, const Eigen::Vector3d& v, const Eigen::Vector3d& r);

  static SE23 Identity() { return SE23(); }
  static SE23 fromMatrix(const Matrix& X, double tolerance = SO3::kOrthonormalTolerance);

  const SO3& rotation() const { return C_; }
  const Eigen::Vector3d& velocity() const { return v_; }
  const Eigen::Vector3d& position() const { return r_; }
  Matrix matrix() const;

  // J_out_this = I; J_out_other = Ad(this).
  SE23 compose(const SE23& other, Jacobian* J_out_this = nullptr, Jacobian* J_out_other = nullptr) const;
  SE23 operator*(const SE23& other) const { return compose(other); }
  // J_out_this = -Ad(this^-1).
  SE23 inverse(Jacobian* J_out_this = nullptr) const;
  // Acts on a point as a pose (C p + r); J_out_this = [-(C p + r)^x, 0, I], J_out_p = C.
  Eigen::Vector3d act(const Eigen::Vector3d& p, Eigen::Matrix<double, 3, 9>* J_out_this = nullptr,
                      Eigen::Matrix3d* J_out_p = nullptr) const;

  static SE23 Exp(const Tangent& xi);
  Tangent Log() const;
  static Matrix hat(const Tangent& xi);
  static Tangent vee(const Matrix& xi_hat);
  // [[C, 0, 0], [v^x C, C, 0], [r^x C, 0, C]].
  Jacobian Adjoint() const;

  static Jacobian leftJacobian(const Tangent& xi);
  static Jacobian leftJacobianInverse(const Tangent& xi);
  static Jacobian rightJacobian(const Tangent& xi) { return leftJacobian(-xi); }
  static Jacobian rightJacobianInverse(const Tangent& xi) { return leftJacobianInverse(-xi); }

  SE23 plus(const Tangent& delta) const;
  Tangent minus(const SE23& Xbar) const;

  bool isApprox(const SE23& other, double tolerance) const;

 private:
  SO3 C_;
  Eigen::Vector3d v_;
  Eigen::Vector3d r_;
};

}  // namespace obscal
