// A residual block of the calibrator's window: a cost function, its parameter blocks and whether
// the robust loss applies; plus its linearisation for marginalisation and the gate
// (docs/derivations.md (D37)).
#pragma once

#include <map>
#include <memory>
#include <vector>

#include <ceres/cost_function.h>
#include <ceres/manifold.h>

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace obscal::detail {

// A parameter block: its storage and, for poses, its manifold (nullptr: Euclidean).
struct Block {
  double* data = nullptr;
  int ambient_size = 0;
  int tangent_size = 0;
  const ceres::Manifold* manifold = nullptr;
};

struct Factor {
  std::shared_ptr<ceres::CostFunction> cost;
  std::vector<Block> blocks;
  bool robust = false;
};

// A factor evaluated at the current values: whitened residual and tangent-space Jacobians, both
// multiplied by sqrt(rho'(|r|^2)) of the Huber loss when the factor is robust (iteratively
// reweighted linearisation, as Ceres' own loss correction does to first order).
struct Linearization {
  Eigen::VectorXd residual;
  std::vector<Eigen::MatrixXd> jacobians;  // one per block, residual rows x tangent columns
};

// Throws NumericalFailure when the cost function fails to evaluate.
Linearization linearize(const Factor& factor, double huber_scale);

// The Gauss-Newton system of `factors` at the current values, H = sum J^T J (sparse) and
// g = sum J^T r, over n tangent columns: block b's columns start at offset.at(b.data) (every block
// of every factor must have one). Sparse because a window's poses form a chain: its H is
// block-tridiagonal with a dense border (the calibration), and is eliminated in O(n).
// Throws NumericalFailure when a residual or Jacobian is not finite (or fails to evaluate).
struct LinearSystem {
  Eigen::SparseMatrix<double> H;
  Eigen::VectorXd g;
};
LinearSystem linearSystem(const std::vector<Factor>& factors, const std::map<const double*, int>& offset, int n,
                          double huber_scale);

// The Huber threshold of a robust factor, in whitened units: huber_scale for a factor of up to 6
// residuals (a pose), growing as sqrt(residuals / 6) beyond (a target image's 2 per corner): the
// loss acts on the factor's summed square, whose expected value is its residual count, so that an
// image of many corners is down-weighted at the per-residual level of a pose, not always
// (docs/derivations.md (D115)).
double huberThreshold(const Factor& factor, double huber_scale);

// x [-] x0 for a block: the manifold's Minus, or the difference for a Euclidean block.
Eigen::VectorXd blockDelta(const Block& block, const double* x, const double* x0);

// Writes d r / d x (ambient, row-major rows x ambient_size) of a residual that is linear in
// x [-] x0 with tangent Jacobian J_tangent: J_tangent * MinusJacobian(x) (exact at x = x0, first
// order nearby), or J_tangent itself for a Euclidean block.
void writeLinearJacobian(const Block& block, const Eigen::MatrixXd& J_tangent, const double* x, double* out);

}  // namespace obscal::detail
