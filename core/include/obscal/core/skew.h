// The cross-product (skew-symmetric) operator on R^3 and its inverse.
//
// hat(a) * b == a.cross(b); vee(hat(a)) == a. Written a^x in docs/derivations.md (D1).
#pragma once

#include <Eigen/Core>

namespace obscal {

inline Eigen::Matrix3d skew(const Eigen::Vector3d& a) {
  Eigen::Matrix3d m;
  m << 0.0, -a.z(), a.y(),  //
      a.z(), 0.0, -a.x(),   //
      -a.y(), a.x(), 0.0;
  return m;
}

// Reads the vector from the antisymmetric part, so a nearly skew matrix maps to its nearest vector.
inline Eigen::Vector3d unskew(const Eigen::Matrix3d& m) {
  return 0.5 * Eigen::Vector3d(m(2, 1) - m(1, 2), m(0, 2) - m(2, 0), m(1, 0) - m(0, 1));
}

}  // namespace obscal
