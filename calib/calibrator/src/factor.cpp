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
  ambient.reserve(factor.blocks.size());
  jacobian_ptrs.reserve(factor.blocks.size());
  params.reserve(factor.blocks.size());
  out.jacobians.reserve(factor.blocks.size());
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

LinearSystem linearSystem(const std::vector<Factor>& factors, const std::map<const double*, int>& offset, int n,
                          double huber_scale) {
  // H accumulated per block pair, keyed (column offset, row offset): in that order the pairs fill
  // the column-major sparse matrix column by column, each column's rows ascending.
  std::map<std::pair<int, int>, Eigen::MatrixXd> blocks;
  LinearSystem out;
  out.g = Eigen::VectorXd::Zero(n);
  for (const Factor& f : factors) {
    const Linearization lin = linearize(f, huber_scale);
    bool finite = lin.residual.allFinite();
    for (const Eigen::MatrixXd& J : lin.jacobians) finite = finite && J.allFinite();
    if (!finite) throw NumericalFailure("calibrator: a factor's residual or Jacobian is not finite");
    for (std::size_t i = 0; i < f.blocks.size(); ++i) {
      const int oi = offset.at(f.blocks[i].data);
      out.g.segment(oi, f.blocks[i].tangent_size).noalias() += lin.jacobians[i].transpose() * lin.residual;
      for (std::size_t j = 0; j < f.blocks.size(); ++j) {
        const int oj = offset.at(f.blocks[j].data);
        auto [it, fresh] = blocks.try_emplace({oj, oi});
        if (fresh) it->second.setZero(f.blocks[i].tangent_size, f.blocks[j].tangent_size);
        it->second.noalias() += lin.jacobians[i].transpose().lazyProduct(lin.jacobians[j]);  // small: no GEMM
      }
    }
  }
  Eigen::VectorXi column_entries = Eigen::VectorXi::Zero(n);
  for (const auto& [at, H_ij] : blocks) column_entries.segment(at.first, H_ij.cols()).array() += H_ij.rows();
  out.H.resize(n, n);
  out.H.reserve(column_entries);
  for (const auto& [at, H_ij] : blocks) {
    for (int c = 0; c < H_ij.cols(); ++c) {
      for (int r = 0; r < H_ij.rows(); ++r) out.H.insert(at.second + r, at.first + c) = H_ij(r, c);
    }
  }
  out.H.makeCompressed();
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
