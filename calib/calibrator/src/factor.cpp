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
    throw NumericalFailure("calibrator: a cost function failed to evaluate during linearisation");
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
  // The blocks in column order, and H accumulated per block pair: pairs[slot[i * count + j]] holds
  // H_ij (rows of block i, columns of block j) once a factor couples them.
  std::vector<int> starts;
  for (const auto& [data, at] : offset) starts.push_back(at);
  std::sort(starts.begin(), starts.end());
  std::vector<int> index_at(static_cast<std::size_t>(n), -1);
  for (std::size_t b = 0; b < starts.size(); ++b) index_at[static_cast<std::size_t>(starts[b])] = static_cast<int>(b);
  const std::size_t count = starts.size();
  std::vector<int> slot(count * count, -1);
  std::vector<Eigen::MatrixXd> pairs;
  LinearSystem out;
  out.g = Eigen::VectorXd::Zero(n);
  std::vector<std::size_t> ids;
  for (const Factor& f : factors) {
    const Linearization lin = linearize(f, huber_scale);
    bool finite = lin.residual.allFinite();
    for (const Eigen::MatrixXd& J : lin.jacobians) finite = finite && J.allFinite();
    if (!finite) throw NumericalFailure("calibrator: a factor's residual or Jacobian is not finite at the current estimate");
    ids.clear();
    for (const Block& b : f.blocks) ids.push_back(static_cast<std::size_t>(index_at[static_cast<std::size_t>(offset.at(b.data))]));
    for (std::size_t i = 0; i < f.blocks.size(); ++i) {
      out.g.segment(starts[ids[i]], f.blocks[i].tangent_size).noalias() += lin.jacobians[i].transpose() * lin.residual;
      for (std::size_t j = 0; j < f.blocks.size(); ++j) {
        int& k = slot[ids[i] * count + ids[j]];
        if (k < 0) {
          k = static_cast<int>(pairs.size());
          pairs.push_back(Eigen::MatrixXd::Zero(f.blocks[i].tangent_size, f.blocks[j].tangent_size));
        }
        pairs[static_cast<std::size_t>(k)].noalias() += lin.jacobians[i].transpose().lazyProduct(lin.jacobians[j]);  // small: no GEMM
      }
    }
  }
  // Compressed column storage written directly, column block by column block, rows ascending.
  std::vector<int> column_start(static_cast<std::size_t>(n) + 1, 0);
  for (std::size_t j = 0; j < count; ++j) {
    for (std::size_t i = 0; i < count; ++i) {
      const int k = slot[i * count + j];
      if (k < 0) continue;
      const Eigen::MatrixXd& H_ij = pairs[static_cast<std::size_t>(k)];
      for (int c = 0; c < H_ij.cols(); ++c) column_start[static_cast<std::size_t>(starts[j] + c) + 1] += static_cast<int>(H_ij.rows());
    }
  }
  for (int c = 0; c < n; ++c) column_start[static_cast<std::size_t>(c) + 1] += column_start[static_cast<std::size_t>(c)];
  out.H.resize(n, n);
  out.H.resizeNonZeros(column_start.back());
  std::copy(column_start.begin(), column_start.end(), out.H.outerIndexPtr());
  int* rows = out.H.innerIndexPtr();
  double* values = out.H.valuePtr();
  for (std::size_t j = 0; j < count; ++j) {
    for (std::size_t i = 0; i < count; ++i) {
      const int k = slot[i * count + j];
      if (k < 0) continue;
      const Eigen::MatrixXd& H_ij = pairs[static_cast<std::size_t>(k)];
      for (int c = 0; c < H_ij.cols(); ++c) {
        // Column starts[j] + c: the row blocks come in ascending order, so its entries are appended.
        int& next = column_start[static_cast<std::size_t>(starts[j] + c)];
        for (int r = 0; r < H_ij.rows(); ++r, ++next) {
          rows[next] = starts[i] + r;
          values[next] = H_ij(r, c);
        }
      }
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
