// The ambient Jacobian of a pose parameter block (7 doubles, Se3Manifold) from a tangent Jacobian,
// shared by the calibrator's cost functions (cost_functions.h).
//
// Contract: writes J_tangent * MinusJacobian(x) (Rows x 7, row-major) to out; Ceres multiplies it by
// PlusJacobian(x), and MinusJacobian * PlusJacobian = I makes the product exactly J_tangent.
#pragma once

#include <Eigen/Core>

#include "obscal/core/ceres_manifolds.h"

namespace obscal::detail {

inline const Se3Manifold& se3Manifold() {
  static const Se3Manifold manifold;
  return manifold;
}

using PoseMinusJacobian = Eigen::Matrix<double, 6, 7, Eigen::RowMajor>;

// MinusJacobian(x) of the pose block x: for costs that write many rows against one block.
inline PoseMinusJacobian poseMinusJacobian(const double* x) {
  PoseMinusJacobian minus_jacobian;
  se3Manifold().MinusJacobian(x, minus_jacobian.data());
  return minus_jacobian;
}

template <int Rows>
void writePoseJacobian(const Eigen::Matrix<double, Rows, 6>& J_tangent, const double* x, double* out) {
  Eigen::Map<Eigen::Matrix<double, Rows, 7, Eigen::RowMajor>>{out} = J_tangent * poseMinusJacobian(x);
}

}  // namespace obscal::detail
