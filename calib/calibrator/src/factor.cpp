#include "factor.h"

#include <algorithm>
#include <cmath>

#include "obscal/core/errors.h"

namespace obscal::detail {

Linearization linearize(const Factor& factor, double huber_scale) {
  const int rows = factor.cost->num_residuals();
  Linearization out;
  out.residual.resize(rows);
  std::vector<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> ambient;
  std::vector<double*> jacobian_ptrs;
  std::vector<const double*> params;
  for (const Block& b : factor.blocks) {
    ambient.emplace_back(rows, b.ambient_size);
    params.push_back(b.data);
  }
  for (auto& a : ambient) jacobian_ptrs.push_back(a.data());
  if (!factor.cost->Evaluate(params.data(), out.residual.data(), jacobian_ptrs.data())) {
    throw Error("calibrator: a cost function failed to evaluate during linearisation");
  }
  for (std::size_t k = 0; k < factor.blocks.size(); ++k) {
    const Block& b = factor.blocks[k];
    if (b.manifold) {
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> plus(b.ambient_size, b.tangent_size);
      b.manifold->PlusJacobian(b.data, plus.data());
      out.jacobians.emplace_back(ambient[k] * plus);
    } else {
      out.jacobians.emplace_back(ambient[k]);
    }
  }
  if (factor.robust) {
    const double s = out.residual.squaredNorm();
    const double a = huberThreshold(factor, huber_scale);
    if (s > a * a) {
      const double weight = std::sqrt(a / std::sqrt(s));  // sqrt(rho'(s)) of Huber
      out.residual *= weight;
      for (auto& J : out.jacobians) J *= weight;
    }
  }
  return out;
}

double huberThreshold(const Factor& factor, double huber_scale) {
  return huber_scale * std::max(1.0, std::sqrt(factor.cost->num_residuals() / 6.0));
}

Eigen::VectorXd blockDelta(const Block& block, const double* x, const double* x0) {
  Eigen::VectorXd delta(block.tangent_size);
  if (block.manifold) {
    block.manifold->Minus(x, x0, delta.data());
  } else {
    delta = Eigen::Map<const Eigen::VectorXd>(x, block.ambient_size) - Eigen::Map<const Eigen::VectorXd>(x0, block.ambient_size);
  }
  return delta;
}

void writeLinearJacobian(const Block& block, const Eigen::MatrixXd& J_tangent, const double* x, double* out) {
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  Eigen::Map<RowMajor> J(out, J_tangent.rows(), block.ambient_size);
  if (block.manifold) {
    RowMajor minus(block.tangent_size, block.ambient_size);
    block.manifold->MinusJacobian(x, minus.data());
    J = J_tangent * minus;
  } else {
    J = J_tangent;
  }
}

}  // namespace obscal::detail
