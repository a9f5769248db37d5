// Ceres manifolds for SO(3) and SE(3) with the project's left perturbation.
//
// Contract (ceres::Manifold): Plus(x, delta) = x [+] delta, Minus(y, x) = y [-] x with
//   x [+] (y [-] x) = y, and Plus/MinusJacobian evaluated at delta = 0 / y = x. Ceres' own invariant
//   matchers (ceres/manifold_test_utils.h) check these in test/core/ceres_manifolds_test.cpp.
//
// Memory layout of the parameter blocks:
//   So3Manifold:  4 doubles, Hamilton quaternion (x, y, z, w) -- Eigen::Quaterniond::coeffs() order.
//   Se3Manifold:  7 doubles, quaternion (x, y, z, w) of C followed by r (x, y, z).
// Tangent: SO3 -> dphi; SE3 -> (dphi, dr) with C = Exp(dphi) Cbar, r = dr + Exp(dphi) rbar (SE3::plus).
// Minus does not fold the quaternion difference into one hemisphere (its angle is in [0, 2 pi)), so
// that Plus(x, Minus(y, x)) reproduces y's stored quaternion and not -y; near x it equals SO3::minus.
#pragma once

#include <ceres/manifold.h>

#include "obscal/core/se3.h"
#include "obscal/core/so3.h"

namespace obscal {

class So3Manifold final : public ceres::Manifold {
 public:
  int AmbientSize() const override { return 4; }
  int TangentSize() const override { return 3; }
  bool Plus(const double* x, const double* delta, double* x_plus_delta) const override;
  bool PlusJacobian(const double* x, double* jacobian) const override;
  bool Minus(const double* y, const double* x, double* y_minus_x) const override;
  bool MinusJacobian(const double* x, double* jacobian) const override;
};

class Se3Manifold final : public ceres::Manifold {
 public:
  int AmbientSize() const override { return 7; }
  int TangentSize() const override { return 6; }
  bool Plus(const double* x, const double* delta, double* x_plus_delta) const override;
  bool PlusJacobian(const double* x, double* jacobian) const override;
  bool Minus(const double* y, const double* x, double* y_minus_x) const override;
  bool MinusJacobian(const double* x, double* jacobian) const override;
};

// Conversions between the group types and the parameter-block layouts above.
void toParameters(const SO3& C, double* q_xyzw);
void toParameters(const SE3& T, double* q_xyzw_r);
// Normalise the stored quaternion (Ceres may leave it off unit length by rounding).
SO3 so3FromParameters(const double* q_xyzw);
SE3 se3FromParameters(const double* q_xyzw_r);

}  // namespace obscal
