// Checking a Ceres cost function's Jacobians: the tangent Jacobian Ceres sees for a block (the cost's
// ambient Jacobian times the manifold's PlusJacobian for pose blocks) and central differences of the
// residual through the project's own perturbations (numerical_jacobian.h).
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include <ceres/cost_function.h>

#include <Eigen/Core>

#include "numerical_jacobian.h"
#include "obscal/core/ceres_manifolds.h"
#include "obscal/core/se3.h"

namespace obscal::test {

using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

inline std::array<double, 7> parametersOf(const SE3& T) {
  std::array<double, 7> x{};
  toParameters(T, x.data());
  return x;
}

// Residual of `cost` with block k replaced by `x_block`.
inline Eigen::VectorXd residualWith(const ceres::CostFunction& cost, std::vector<const double*> blocks, std::size_t k,
                                    const double* x_block) {
  blocks[k] = x_block;
  Eigen::VectorXd r(cost.num_residuals());
  cost.Evaluate(blocks.data(), r.data(), nullptr);
  return r;
}

// Tangent Jacobian that Ceres computes for block k: J_ambient * PlusJacobian (pose blocks).
inline Eigen::MatrixXd ceresTangentJacobian(const ceres::CostFunction& cost, const std::vector<const double*>& blocks,
                                            std::size_t k, bool pose_block) {
  const int rows = cost.num_residuals();
  std::vector<RowMajorMatrix> ambient;
  std::vector<double*> pointers;
  for (int size : cost.parameter_block_sizes()) ambient.emplace_back(rows, size);
  for (RowMajorMatrix& a : ambient) pointers.push_back(a.data());
  Eigen::VectorXd r(rows);
  cost.Evaluate(blocks.data(), r.data(), pointers.data());
  if (!pose_block) return ambient[k];
  RowMajorMatrix plus(7, 6);
  Se3Manifold().PlusJacobian(blocks[k], plus.data());
  return ambient[k] * plus;
}

// Numerical Jacobian of the residual with respect to a pose block, through SE3::plus.
inline Eigen::MatrixXd numericPoseJacobian(const ceres::CostFunction& cost, const std::vector<const double*>& blocks,
                                           std::size_t k) {
  const SE3 X = se3FromParameters(blocks[k]);
  return centralDifferenceJacobian([&](const SE3& Y) {
    const auto y = parametersOf(Y);
    return residualWith(cost, blocks, k, y.data());
  }, X);
}

// Numerical Jacobian of the residual with respect to a Euclidean block of N doubles.
template <int N>
Eigen::MatrixXd numericEuclideanJacobian(const ceres::CostFunction& cost, const std::vector<const double*>& blocks,
                                         std::size_t k) {
  using Vector = Eigen::Matrix<double, N, 1>;
  const Vector x = Eigen::Map<const Vector>(blocks[k]);
  return centralDifferenceJacobian([&](const Vector& y) { return residualWith(cost, blocks, k, y.data()); }, x);
}

}  // namespace obscal::test
