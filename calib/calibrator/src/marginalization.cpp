#include "marginalization.h"

#include <map>

#include <Eigen/Eigenvalues>

#include "obscal/core/schur_complement.h"

namespace obscal::detail {
namespace {

// r(x) = J* (x [-] x_lin) + r*, over the kept blocks.
class LinearPriorCost final : public ceres::CostFunction {
 public:
  LinearPriorCost(std::vector<Block> blocks, Eigen::MatrixXd J, Eigen::VectorXd r0)
      : blocks_(std::move(blocks)), J_(std::move(J)), r0_(std::move(r0)) {
    set_num_residuals(static_cast<int>(r0_.size()));
    for (const Block& b : blocks_) {
      mutable_parameter_block_sizes()->push_back(b.ambient_size);
      x_lin_.emplace_back(b.data, b.data + b.ambient_size);
    }
  }

  bool Evaluate(const double* const* parameters, double* residuals, double** jacobians) const override {
    Eigen::Map<Eigen::VectorXd> r(residuals, num_residuals());
    r = r0_;
    int col = 0;
    for (std::size_t k = 0; k < blocks_.size(); ++k) {
      const Block& b = blocks_[k];
      r += J_.middleCols(col, b.tangent_size) * blockDelta(b, parameters[k], x_lin_[k].data());
      if (jacobians && jacobians[k]) writeLinearJacobian(b, J_.middleCols(col, b.tangent_size), parameters[k], jacobians[k]);
      col += b.tangent_size;
    }
    return true;
  }

 private:
  std::vector<Block> blocks_;
  std::vector<std::vector<double>> x_lin_;
  Eigen::MatrixXd J_;
  Eigen::VectorXd r0_;
};

}  // namespace

Factor marginalize(const std::vector<Factor>& factors, const std::set<const double*>& removed, double huber_scale) {
  // Assign tangent offsets: removed blocks first (M), then kept (K), in order of appearance.
  std::vector<Block> m_blocks, k_blocks;
  std::map<const double*, int> offset;
  for (const Factor& f : factors) {
    for (const Block& b : f.blocks) {
      if (offset.count(b.data)) continue;
      offset[b.data] = -1;
      (removed.count(b.data) ? m_blocks : k_blocks).push_back(b);
    }
  }
  int n_m = 0, n = 0;
  for (const Block& b : m_blocks) offset[b.data] = n, n += b.tangent_size;
  n_m = n;
  for (const Block& b : k_blocks) offset[b.data] = n, n += b.tangent_size;

  const LinearSystem system = linearSystem(factors, offset, n, huber_scale);

  // H* and b* (header); the helper's ridge keeps the elimination defined when a removed block is only
  // weakly constrained (schur_complement.h).
  const MarginalInformation marginal = schurComplement(system.H, system.g, n_m);
  const Eigen::MatrixXd& H_schur = marginal.information;
  const Eigen::VectorXd& g_schur = marginal.gradient;

  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (H_schur + H_schur.transpose()));
  const double floor = 1e-12 * std::max(1e-300, eig.eigenvalues().cwiseAbs().maxCoeff());
  const Eigen::VectorXd lambda = (eig.eigenvalues().array() > floor).select(eig.eigenvalues(), 0.0);
  const Eigen::VectorXd sqrt_lambda = lambda.cwiseSqrt();
  const Eigen::VectorXd inv_sqrt_lambda = (lambda.array() > 0.0).select(lambda.cwiseSqrt().cwiseInverse(), 0.0);
  // J* = sqrt(L) U^T, r* = sqrt(L)^-1 U^T b*.
  const Eigen::MatrixXd J_star = sqrt_lambda.asDiagonal() * eig.eigenvectors().transpose();
  const Eigen::VectorXd r_star = inv_sqrt_lambda.asDiagonal() * eig.eigenvectors().transpose() * g_schur;

  Factor prior;
  prior.cost = std::make_shared<LinearPriorCost>(k_blocks, J_star, r_star);
  prior.blocks = k_blocks;
  prior.robust = false;
  return prior;
}

}  // namespace obscal::detail
