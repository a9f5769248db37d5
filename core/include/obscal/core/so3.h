// SO(3): rotations of R^3.
//
// Contract
//   An SO3 always holds a proper rotation matrix (C^T C = I, det C = +1 to machine precision).
//   Construction from a matrix or quaternion validates the input against a tolerance and throws
//   InvalidGroupElement when it is violated; within tolerance the input is re-orthonormalised.
//
// Notation (docs/conventions.md): C_ab maps components in frame b to components in frame a.
//   Exp(phi) = exp(phi^x), Log is its inverse on angles in [0, pi].
//   Left perturbation (docs/derivations.md (D5)): C = Exp(dphi) Cbar, so  C.plus(dphi) = Exp(dphi) C  and
//   C.minus(Cbar) = Log(C Cbar^T).
//
// Identities the tests check (test/core/lie_group_properties_test.cpp):
//   Exp(Log(C)) = C;  Log(Exp(phi)) = phi for |phi| < pi;  Adjoint() = C;
//   Exp(Ad_C phi) = C Exp(phi) C^T;  J_l(phi) = J_r(-phi) = C J_r(phi) with C = Exp(phi);
//   Exp(phi + d) ~ Exp(J_l(phi) d) Exp(phi) ~ Exp(phi) Exp(J_r(phi) d).
//
// Memory layout: one Eigen::Matrix3d, column-major.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace obscal {

class SO3 {
 public:
  static constexpr int kDof = 3;
  using Tangent = Eigen::Vector3d;
  using Jacobian = Eigen::Matrix3d;
  using Matrix = Eigen::Matrix3d;

  // Default tolerances for validating user-supplied elements.
  static constexpr double kOrthonormalTolerance = 1e-6;
  static constexpr double kQuaternionNormTolerance = 1e-6;

  SO3() : C_(Matrix::Identity()) {}

  static SO3 Identity() { return SO3(); }
  // Throws InvalidGroupElement if |C^T C - I|_max > tolerance, det(C) <= 0 or C has a non-finite entry.
  static SO3 fromMatrix(const Matrix& C, double tolerance = kOrthonormalTolerance);
  // Hamilton quaternion. Throws InvalidGroupElement if | |q| - 1 | > tolerance or q is not finite.
  static SO3 fromQuaternion(const Eigen::Quaterniond& q, double tolerance = kQuaternionNormTolerance);

  const Matrix& matrix() const { return C_; }
  // Unit quaternion with non-negative w (a unique representative).
  Eigen::Quaterniond quaternion() const;

  SO3 compose(const SO3& other, Jacobian* J_out_this = nullptr, Jacobian* J_out_other = nullptr) const;
  SO3 operator*(const SO3& other) const { return compose(other); }
  SO3 inverse(Jacobian* J_out_this = nullptr) const;
  // C p. J_out_this: -(C p)^x;  J_out_p: C.
  Eigen::Vector3d act(const Eigen::Vector3d& p, Eigen::Matrix3d* J_out_this = nullptr,
                      Eigen::Matrix3d* J_out_p = nullptr) const;

  static SO3 Exp(const Tangent& phi);
  // Angle in [0, pi]; stable near the identity and near a rotation of pi.
  Tangent Log() const;
  static Matrix hat(const Tangent& phi);
  static Tangent vee(const Matrix& phi_hat);
  Jacobian Adjoint() const { return C_; }

  static Jacobian leftJacobian(const Tangent& phi);
  static Jacobian leftJacobianInverse(const Tangent& phi);
  static Jacobian rightJacobian(const Tangent& phi) { return leftJacobian(-phi); }
  static Jacobian rightJacobianInverse(const Tangent& phi) { return leftJacobianInverse(-phi); }

  // Project left perturbation: Exp(delta) * this.
  SO3 plus(const Tangent& delta) const { return Exp(delta).compose(*this); }
  // Log(this * Xbar^-1), so that Xbar.plus(this->minus(Xbar)) == *this.
  Tangent minus(const SO3& Xbar) const;

  bool isApprox(const SO3& other, double tolerance) const;

 private:
  explicit SO3(const Matrix& C) : C_(C) {}
  Matrix C_;
};

}  // namespace obscal
