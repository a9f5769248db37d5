// The Schur complement (core/schur_complement.h) against the closed forms it stands for.
#include "obscal/core/schur_complement.h"

#include <random>

#include <gtest/gtest.h>

#include "random_elements.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <Eigen/QR>

#include "obscal/core/errors.h"

namespace obscal {
namespace {

struct SchurCase {
  const char* name;
  int rows;        // of the whitened Jacobian A
  int eliminated;  // leading columns
  int kept;
  bool duplicate_eliminated_column;  // A_e rank-deficient: its last column repeats its first
};

class SchurComplementTest : public ::testing::TestWithParam<SchurCase> {};

TEST_P(SchurComplementTest, MatchesThePseudoInverseFormula) {
  const SchurCase& c = GetParam();
  std::mt19937 rng(11);
  Eigen::MatrixXd A = test::randomGaussianMatrix(rng, c.rows, c.eliminated + c.kept);
  if (c.duplicate_eliminated_column) A.col(c.eliminated - 1) = A.col(0);
  const Eigen::VectorXd r = test::randomGaussianMatrix(rng, c.rows, 1);
  const Eigen::MatrixXd H = A.transpose() * A;
  const Eigen::VectorXd g = A.transpose() * r;

  // Closed form: H_kk - H_ke H_ee^+ H_ek (the plain inverse when H_ee is regular).
  const Eigen::MatrixXd H_ee = H.topLeftCorner(c.eliminated, c.eliminated);
  const Eigen::MatrixXd H_ke = H.bottomLeftCorner(c.kept, c.eliminated);
  const Eigen::MatrixXd H_ee_inv = c.duplicate_eliminated_column
                                       ? Eigen::MatrixXd(H_ee.completeOrthogonalDecomposition().pseudoInverse())
                                       : Eigen::MatrixXd(H_ee.inverse());
  const Eigen::MatrixXd expected = H.bottomRightCorner(c.kept, c.kept) - H_ke * H_ee_inv * H_ke.transpose();
  const Eigen::VectorXd expected_g = g.tail(c.kept) - H_ke * H_ee_inv * g.head(c.eliminated);
  const double scale = H.norm();

  const MarginalInformation dense = schurComplement(H, g, c.eliminated);
  EXPECT_LT((dense.information - expected).norm(), 1e-9 * scale);
  EXPECT_LT((dense.gradient - expected_g).norm(), 1e-9 * scale * (1.0 + r.norm()));

  const Eigen::SparseMatrix<double> H_sparse(H.sparseView());
  const MarginalInformation sparse = schurComplement(H_sparse, g, c.eliminated);
  EXPECT_LT((sparse.information - expected).norm(), 1e-9 * scale);
  EXPECT_LT((sparse.gradient - expected_g).norm(), 1e-9 * scale * (1.0 + r.norm()));
  EXPECT_LT((schurComplement(H_sparse, c.eliminated) - expected).norm(), 1e-9 * scale);

  const Eigen::MatrixXd R =
      schurComplementSqrt(A.leftCols(c.eliminated), A.rightCols(c.kept), 1e-10 * A.norm());
  EXPECT_EQ(R.rows(), c.rows - (c.eliminated - (c.duplicate_eliminated_column ? 1 : 0)));
  EXPECT_LT((R.transpose() * R - expected).norm(), 1e-9 * scale);
}

INSTANTIATE_TEST_SUITE_P(Cases, SchurComplementTest,
                         ::testing::Values(SchurCase{"Regular", 20, 5, 3, false},
                                           SchurCase{"RankDeficientEliminatedBlock", 20, 5, 3, true},
                                           SchurCase{"OneKept", 12, 6, 1, false}),
                         [](const ::testing::TestParamInfo<SchurCase>& param_info) {
                           return std::string(param_info.param.name);
                         });

TEST(SchurComplementEdgeTest, NothingEliminatedKeepsEverything) {
  std::mt19937 rng(3);
  const Eigen::MatrixXd A = test::randomGaussianMatrix(rng, 8, 3);
  const Eigen::MatrixXd H = A.transpose() * A;
  EXPECT_LT((schurComplement(H, Eigen::VectorXd::Ones(3), 0).information - H).norm(), 1e-12 * H.norm());
  EXPECT_LT((schurComplement(Eigen::SparseMatrix<double>(H.sparseView()), 0) - H).norm(), 1e-12 * H.norm());
  EXPECT_EQ(schurComplement(Eigen::SparseMatrix<double>(H.sparseView()), Eigen::VectorXd::Ones(3), 0).gradient,
            Eigen::VectorXd::Ones(3));
  EXPECT_EQ(schurComplementSqrt(Eigen::MatrixXd(8, 0), A, 1e-12), A);
}

TEST(SchurComplementEdgeTest, RejectsSizesThatDoNotFit) {
  const Eigen::MatrixXd H = Eigen::MatrixXd::Identity(3, 3);
  EXPECT_THROW(schurComplement(H, Eigen::VectorXd::Ones(3), 4), InvalidArgument);
  EXPECT_THROW(schurComplement(H, Eigen::VectorXd::Ones(2), 1), InvalidArgument);
  EXPECT_THROW(schurComplement(Eigen::SparseMatrix<double>(H.sparseView()), Eigen::VectorXd::Ones(2), 1),
               InvalidArgument);
  EXPECT_THROW(schurComplementSqrt(Eigen::MatrixXd::Ones(3, 1), Eigen::MatrixXd::Ones(4, 1), 1e-12), InvalidArgument);
}

}  // namespace
}  // namespace obscal
