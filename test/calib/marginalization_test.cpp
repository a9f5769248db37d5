// Marginalisation into a linear prior (calib/calibrator/src/marginalization.h) on small
// linear-Gaussian problems, against the dense closed form: the marginal of the kept blocks has the
// information ((H^-1)_KK)^-1 and the mean (-H^-1 g)_K; and the sparse system H, g it is built from
// (linearSystem, factor.h).
#include "marginalization.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "random_elements.h"

#include <Eigen/LU>

#include "obscal/core/ceres_manifolds.h"
#include "obscal/core/errors.h"
#include "obscal/core/se3.h"

namespace obscal::detail {
namespace {

const Se3Manifold kSe3;

// r = sum_k A_k (x_k [-] x0_k) - b: linear in the tangents, as the closed form assumes.
class LinearTangentCost final : public ceres::CostFunction {
 public:
  LinearTangentCost(std::vector<Block> blocks, std::vector<std::vector<double>> x0, std::vector<Eigen::MatrixXd> A,
                    Eigen::VectorXd b)
      : blocks_(std::move(blocks)), x0_(std::move(x0)), A_(std::move(A)), b_(std::move(b)) {
    set_num_residuals(static_cast<int>(b_.size()));
    for (const Block& block : blocks_) mutable_parameter_block_sizes()->push_back(block.ambient_size);
  }
  bool Evaluate(const double* const* x, double* residuals, double** jacobians) const override {
    Eigen::Map<Eigen::VectorXd> r(residuals, num_residuals());
    r = -b_;
    for (std::size_t k = 0; k < blocks_.size(); ++k) {
      r += A_[k] * blockDelta(blocks_[k], x[k], x0_[k].data());
      if (jacobians && jacobians[k]) writeLinearJacobian(blocks_[k], A_[k], x[k], jacobians[k]);
    }
    return true;
  }

 private:
  std::vector<Block> blocks_;
  std::vector<std::vector<double>> x0_;
  std::vector<Eigen::MatrixXd> A_;
  Eigen::VectorXd b_;
};

struct MarginalCase {
  const char* name;
  bool manifold;      // block 1 (removed) and block 2 (kept) are SE(3) poses
  bool huber_active;  // one robust factor's residual is far beyond the Huber scale
};

class MarginalizationTest : public ::testing::TestWithParam<MarginalCase> {};

TEST_P(MarginalizationTest, GivesTheMarginalInformationAndMean) {
  const MarginalCase& c = GetParam();
  std::mt19937 rng(5);
  constexpr double kHuber = 1.0;
  // Blocks: 0 removed (Euclidean 2), 1 removed, 2 kept, 3 kept (Euclidean 1).
  std::array<std::vector<double>, 4> storage;
  std::array<Block, 4> blocks;
  storage[0] = {0.3, -0.2};
  storage[3] = {1.5};
  for (int k : {1, 2}) {
    if (c.manifold) {
      storage[static_cast<std::size_t>(k)].resize(7);
      SE3::Tangent xi;
      xi << 0.2 * k, -0.1, 0.3, 1.0, -2.0 * k, 0.5;
      toParameters(SE3().plus(xi), storage[static_cast<std::size_t>(k)].data());
    } else {
      storage[static_cast<std::size_t>(k)] = {0.1 * k, 0.2, -0.3};
    }
  }
  for (std::size_t k = 0; k < 4; ++k) {
    const bool pose = c.manifold && (k == 1 || k == 2);
    const int ambient = static_cast<int>(storage[k].size());
    blocks[k] = {storage[k].data(), ambient, pose ? 6 : ambient, pose ? &kSe3 : nullptr};
  }
  // Factors (block indices): a prior on 0, 0-1, 1-2, 1-3 (robust), 2-3; plus one on 2 and 3 so
  // that the joint problem is well posed.
  const std::vector<std::vector<int>> touches = {{0}, {0, 1}, {1, 2}, {1, 3}, {2, 3}};
  std::vector<Factor> factors;
  for (std::size_t f = 0; f < touches.size(); ++f) {
    std::vector<Block> fb;
    std::vector<std::vector<double>> x0;
    std::vector<Eigen::MatrixXd> A;
    int rows = 0;
    for (int k : touches[f]) rows = std::max(rows, blocks[static_cast<std::size_t>(k)].tangent_size);
    rows += 2;
    for (int k : touches[f]) {
      const Block& b = blocks[static_cast<std::size_t>(k)];
      fb.push_back(b);
      x0.push_back(storage[static_cast<std::size_t>(k)]);  // the linearisation point: zero tangent there
      A.push_back(test::randomGaussianMatrix(rng, rows, b.tangent_size));
    }
    const bool robust = f == 3;
    Eigen::VectorXd b = test::randomGaussianMatrix(rng, rows, 1, robust && c.huber_active ? 20.0 : 0.1);
    Factor factor;
    factor.cost = std::make_shared<LinearTangentCost>(fb, x0, A, b);
    factor.blocks = fb;
    factor.robust = robust;
    factors.push_back(factor);
  }
  const std::set<const double*> removed = {storage[0].data(), storage[1].data()};

  // The closed form: stack the (Huber-weighted) whitened rows, H = J^T J, g = J^T r.
  std::array<int, 4> offset{};
  int n = 0;
  for (std::size_t k = 0; k < 4; ++k) offset[k] = n, n += blocks[k].tangent_size;
  const int n_removed = offset[2];
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(n);
  for (std::size_t f = 0; f < factors.size(); ++f) {
    Factor plain = factors[f];
    plain.robust = false;
    Linearization lin = linearize(plain, kHuber);  // tangent Jacobians A_k, residual -b
    if (factors[f].robust) {
      // Huber: rho(s) = 2 k sqrt(s) - k^2 beyond s = k^2; the rows are weighted by sqrt(rho'(s)) = sqrt(k / |r|),
      // k the factor's threshold (kHuber scaled by its residual count, D115).
      const double k = huberThreshold(factors[f], kHuber);
      const double norm = lin.residual.norm();
      EXPECT_EQ(norm > k, c.huber_active) << norm;
      const double w = norm > k ? std::sqrt(k / norm) : 1.0;
      lin.residual *= w;
      for (Eigen::MatrixXd& J : lin.jacobians) J *= w;
    }
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(lin.residual.size(), n);
    for (std::size_t j = 0; j < touches[f].size(); ++j) {
      const int k = touches[f][j];
      J.middleCols(offset[static_cast<std::size_t>(k)], blocks[static_cast<std::size_t>(k)].tangent_size) =
          lin.jacobians[j];
    }
    H += J.transpose() * J;
    g += J.transpose() * lin.residual;
  }
  const Eigen::MatrixXd covariance = H.inverse();
  const Eigen::MatrixXd expected_information = covariance.bottomRightCorner(n - n_removed, n - n_removed).inverse();
  const Eigen::VectorXd expected_mean = (-covariance * g).tail(n - n_removed);

  const Factor prior = marginalize(factors, removed, kHuber);
  ASSERT_EQ(prior.blocks.size(), 2u);
  EXPECT_EQ(prior.blocks[0].data, storage[2].data());
  EXPECT_EQ(prior.blocks[1].data, storage[3].data());
  EXPECT_FALSE(prior.robust);
  const Linearization p = linearize(prior, kHuber);
  Eigen::MatrixXd J_star(p.residual.size(), n - n_removed);
  J_star << p.jacobians[0], p.jacobians[1];
  const Eigen::MatrixXd information = J_star.transpose() * J_star;
  const Eigen::VectorXd mean = -information.inverse() * (J_star.transpose() * p.residual);
  const double scale = expected_information.norm();
  EXPECT_LT((information - expected_information).norm(), 1e-8 * scale) << information << "\n\n" << expected_information;
  EXPECT_LT((mean - expected_mean).norm(), 1e-8 * (1.0 + expected_mean.norm())) << mean.transpose() << "\n"
                                                                                   << expected_mean.transpose();
}

INSTANTIATE_TEST_SUITE_P(Cases, MarginalizationTest,
                         ::testing::Values(MarginalCase{"Euclidean", false, false},
                                           MarginalCase{"WithManifoldBlocks", true, false},
                                           MarginalCase{"WithHuberLossActive", false, true},
                                           MarginalCase{"WithManifoldBlocksAndHuberLoss", true, true}),
                         [](const ::testing::TestParamInfo<MarginalCase>& param_info) {
                           return std::string(param_info.param.name);
                         });

// The prior is the marginal at any point, not only where it was built: moving a kept block by a
// tangent step d changes the prior's residual by J* d (exact for Euclidean blocks, first order on SE(3)).
TEST(MarginalizationPriorTest, IsLinearInTheKeptTangent) {
  std::mt19937 rng(9);
  std::vector<double> removed_block = {0.5, -1.0}, kept_block = {2.0, 1.0, -0.5};
  const Block removed{removed_block.data(), 2, 2, nullptr};
  const Block kept{kept_block.data(), 3, 3, nullptr};
  Factor f;
  f.blocks = {removed, kept};
  const std::vector<Eigen::MatrixXd> A = {test::randomGaussianMatrix(rng, 6, 2), test::randomGaussianMatrix(rng, 6, 3)};
  f.cost = std::make_shared<LinearTangentCost>(f.blocks, std::vector<std::vector<double>>{removed_block, kept_block}, A,
                                               test::randomGaussianMatrix(rng, 6, 1));
  const Factor prior = marginalize({f}, {removed_block.data()}, 1.0);
  const Linearization at_lin = linearize(prior, 1.0);
  const Eigen::Vector3d d(0.1, -0.2, 0.05);
  Eigen::Map<Eigen::Vector3d>(kept_block.data()) += d;
  const Linearization moved = linearize(prior, 1.0);
  EXPECT_LT((moved.residual - at_lin.residual - at_lin.jacobians[0] * d).norm(), 1e-12);
}

// The sparse Gauss-Newton system (factor.h) against the stacked dense Jacobian: blocks whose
// columns are not in the order the factors name them, a block pair that several factors share,
// and a manifold block.
TEST(LinearSystemTest, MatchesTheStackedJacobian) {
  std::mt19937 rng(13);
  std::vector<double> a = {0.4, -0.1, 0.7}, c = {1.2, 0.3};
  std::vector<double> pose(7);
  SE3::Tangent xi;
  xi << 0.3, -0.2, 0.1, 2.0, -1.0, 0.5;
  toParameters(SE3().plus(xi), pose.data());
  const Block A{a.data(), 3, 3, nullptr}, P{pose.data(), 7, 6, &kSe3}, C{c.data(), 2, 2, nullptr};
  // Columns: C first, then A, then the pose.
  const std::map<const double*, int> offset = {{c.data(), 0}, {a.data(), 2}, {pose.data(), 5}};
  constexpr int kColumns = 11;
  const std::vector<std::vector<Block>> touches = {{A, P}, {P, C}, {C, A, P}, {A}};
  std::vector<Factor> factors;
  for (const std::vector<Block>& blocks : touches) {
    std::vector<std::vector<double>> x0;
    std::vector<Eigen::MatrixXd> J;
    for (const Block& b : blocks) {
      x0.emplace_back(b.data, b.data + b.ambient_size);
      J.push_back(test::randomGaussianMatrix(rng, 7, b.tangent_size));
    }
    Factor f;
    f.blocks = blocks;
    f.cost = std::make_shared<LinearTangentCost>(blocks, x0, J, test::randomGaussianMatrix(rng, 7, 1));
    factors.push_back(f);
  }
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(kColumns, kColumns);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(kColumns);
  for (const Factor& f : factors) {
    const Linearization lin = linearize(f, 1.0);
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(lin.residual.size(), kColumns);
    for (std::size_t k = 0; k < f.blocks.size(); ++k) {
      J.middleCols(offset.at(f.blocks[k].data), f.blocks[k].tangent_size) = lin.jacobians[k];
    }
    H += J.transpose() * J;
    g += J.transpose() * lin.residual;
  }
  const LinearSystem system = linearSystem(factors, offset, kColumns, 1.0);
  ASSERT_TRUE(system.H.isCompressed());
  EXPECT_LT((Eigen::MatrixXd(system.H) - H).norm(), 1e-12 * H.norm()) << Eigen::MatrixXd(system.H) << "\n\n" << H;
  EXPECT_LT((system.g - g).norm(), 1e-12 * g.norm());
  // Every column's rows ascend (compressed column storage as Eigen's algorithms expect it).
  for (int col = 0; col < kColumns; ++col) {
    for (int k = system.H.outerIndexPtr()[col] + 1; k < system.H.outerIndexPtr()[col + 1]; ++k) {
      EXPECT_LT(system.H.innerIndexPtr()[k - 1], system.H.innerIndexPtr()[k]) << "column " << col;
    }
  }
}

TEST(LinearSystemTest, RefusesANonFiniteResidual) {
  std::vector<double> a = {std::nan(""), 0.0};
  const Block A{a.data(), 2, 2, nullptr};
  Factor f;
  f.blocks = {A};
  f.cost = std::make_shared<LinearTangentCost>(f.blocks, std::vector<std::vector<double>>{{0.0, 0.0}},
                                               std::vector<Eigen::MatrixXd>{Eigen::MatrixXd::Identity(2, 2)},
                                               Eigen::VectorXd::Zero(2));
  EXPECT_THROW(linearSystem({f}, {{a.data(), 0}}, 2, 1.0), NumericalFailure);
}

}  // namespace
}  // namespace obscal::detail
