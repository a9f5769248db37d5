#include "obscal/core/schur_complement.h"

#include <algorithm>
#include <string>

#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <Eigen/SparseCholesky>

#include "obscal/core/errors.h"

namespace obscal {
namespace {

void checkSquare(Eigen::Index rows, Eigen::Index cols, int eliminated, const char* what) {
  if (rows != cols || eliminated < 0 || eliminated > rows) {
    throw InvalidArgument(std::string(what) + ": information must be square with 0 <= eliminated (" +
                          std::to_string(eliminated) + ") <= " + std::to_string(rows) + ", got " +
                          std::to_string(rows) + "x" + std::to_string(cols));
  }
}

}  // namespace

MarginalInformation schurComplement(const Eigen::MatrixXd& H, const Eigen::VectorXd& g, int eliminated) {
  checkSquare(H.rows(), H.cols(), eliminated, "schurComplement");
  if (g.size() != H.rows()) throw InvalidArgument("schurComplement: gradient size differs from the information's");
  if (eliminated == 0) return {H, g};
  const Eigen::Index n_e = eliminated;
  const Eigen::Index n_k = H.rows() - n_e;
  const Eigen::MatrixXd H_ee = H.topLeftCorner(n_e, n_e);
  const Eigen::VectorXd ridge = kSchurRidge * H_ee.diagonal().cwiseAbs().cwiseMax(1.0);
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(H_ee + Eigen::MatrixXd(ridge.asDiagonal()));
  const Eigen::MatrixXd H_ke = H.bottomLeftCorner(n_k, n_e);
  MarginalInformation out;
  out.information = H.bottomRightCorner(n_k, n_k) - H_ke * ldlt.solve(H_ke.transpose());
  out.gradient = g.tail(n_k) - H_ke * ldlt.solve(g.head(n_e));
  return out;
}

MarginalInformation schurComplement(const Eigen::SparseMatrix<double>& H, const Eigen::VectorXd& g, int eliminated) {
  checkSquare(H.rows(), H.cols(), eliminated, "schurComplement");
  if (g.size() != H.rows()) throw InvalidArgument("schurComplement: gradient size differs from the information's");
  if (eliminated == 0) return {Eigen::MatrixXd(H), g};
  const Eigen::Index n_e = eliminated;
  const Eigen::Index n_k = H.rows() - n_e;
  Eigen::SparseMatrix<double> H_ee = H.topLeftCorner(n_e, n_e);
  const Eigen::MatrixXd H_ek = Eigen::MatrixXd(H.topRightCorner(n_e, n_k));
  const Eigen::MatrixXd H_kk = Eigen::MatrixXd(H.bottomRightCorner(n_k, n_k));
  for (Eigen::Index k = 0; k < n_e; ++k) {
    double& diagonal = H_ee.coeffRef(k, k);
    diagonal += kSchurRidge * std::max(1.0, std::abs(diagonal));
  }
  // H_ee = L D L^T in the natural order (no permutation), so H_ke H_ee^-1 H_ek = Y^T D^-1 Y with
  // Y = L^-1 H_ek: one triangular solve instead of two, and H* exactly symmetric.
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::NaturalOrdering<int>> ldlt(H_ee);
  const Eigen::VectorXd D_inverse = ldlt.vectorD().cwiseInverse();
  const Eigen::MatrixXd Y = ldlt.matrixL().solve(H_ek);
  const Eigen::VectorXd y = ldlt.matrixL().solve(g.head(n_e));
  MarginalInformation out;
  out.information = H_kk - Y.transpose() * D_inverse.asDiagonal() * Y;
  out.gradient = g.tail(n_k) - Y.transpose() * D_inverse.asDiagonal() * y;
  return out;
}

Eigen::MatrixXd schurComplement(const Eigen::SparseMatrix<double>& H, int eliminated) {
  return schurComplement(H, Eigen::VectorXd::Zero(H.rows()), eliminated).information;
}

Eigen::MatrixXd schurComplementSqrt(const Eigen::MatrixXd& A_eliminated, const Eigen::MatrixXd& A_kept,
                                    double absolute_level) {
  if (A_eliminated.rows() != A_kept.rows()) {
    throw InvalidArgument("schurComplementSqrt: the eliminated and kept columns must have the same rows");
  }
  if (A_eliminated.cols() == 0) return A_kept;
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A_eliminated);
  const double max_pivot = qr.maxPivot();
  qr.setThreshold(max_pivot > 0.0 ? absolute_level / max_pivot : 1.0);
  const Eigen::Index r = qr.rank();
  // Q^T A_kept: its first r rows are A_kept's component in range(A_e); the rest is R in Q's basis.
  const Eigen::MatrixXd QtAk = qr.householderQ().adjoint() * A_kept;
  return QtAk.bottomRows(A_kept.rows() - r);
}

}  // namespace obscal
