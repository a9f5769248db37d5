// Eliminating parameters from a Gaussian: the Schur complement.
//
// Contract
//   A Gaussian over (x_e, x_k) in information form, H = [H_ee H_ek; H_ke H_kk] (symmetric positive
//   semi-definite) and gradient g = (g_e, g_k), has the marginal over the kept x_k
//     H* = H_kk - H_ke H_ee^-1 H_ek,   g* = g_k - H_ke H_ee^-1 g_e.
//   The eliminated parameters are the leading `eliminated` indices of H (reorder before calling).
//
//   Regularisation of the information forms (dense and sparse): H_ee + E with the diagonal
//   E_ii = kSchurRidge * max(1, |H_ee,ii|), relative to each entry (a Jacobi-scaled ridge): H mixes
//   units, and a ridge relative to the largest entry (a pose's rotation far from the world origin,
//   which grows with |r|^2) would be a real prior on the small ones (its translation). An
//   eliminated direction that no measurement constrains (H_ee v = 0) has H_ke v = 0 as well (H is
//   semi-definite), so it couples to nothing kept: the ridge only keeps the factorisation defined
//   and changes H* by O(kSchurRidge / lambda) relative, where lambda is the smallest non-zero
//   eigenvalue of the Jacobi-scaled H_ee; i.e. the result is the pseudo-inverse formula
//   H_kk - H_ke H_ee^+ H_ek to that precision.
//
//   Square-root form (schurComplementSqrt): from the whitened Jacobian A = [A_e A_k] (H = A^T A),
//   without forming H, R = the component of A_k orthogonal to range(A_e), in an orthonormal basis
//   of that complement, so that R^T R = A_k^T (I - P_e) A_k = H_kk - H_ke H_ee^+ H_ek exactly (P_e the
//   projector onto range(A_e)). range(A_e) comes from a column-pivoted (rank-revealing) QR; directions
//   of A_e whose pivot is at most `absolute_level` count as null. No ridge: the observability analysis
//   needs exact structural nullity, and rounding squared (as in H) would hide it below 1e-8.
//
// Errors: InvalidArgument when the sizes do not fit.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace obscal {

// Relative ridge of the information forms (see above): 1e-12, well above double rounding of each
// diagonal entry, far below any information a measurement carries.
constexpr double kSchurRidge = 1e-12;

struct MarginalInformation {
  Eigen::MatrixXd information;  // H*
  Eigen::VectorXd gradient;     // g*
};

// Dense: H (n x n) and g (n), eliminating the leading `eliminated` indices.
MarginalInformation schurComplement(const Eigen::MatrixXd& H, const Eigen::VectorXd& g, int eliminated);

// Sparse (the eliminated block large and sparse, the kept block small): H* and g*, dense. H_ee is
// factorised in the order given, without a fill-reducing permutation: a chain of poses in time
// order (a block-tridiagonal H_ee, what the calibrator eliminates) has no fill and costs O(n),
// where the dense form costs O(n^3).
MarginalInformation schurComplement(const Eigen::SparseMatrix<double>& H, const Eigen::VectorXd& g, int eliminated);
// The same without a gradient: H* only.
Eigen::MatrixXd schurComplement(const Eigen::SparseMatrix<double>& H, int eliminated);

// Square-root form: A_eliminated and A_kept have the same rows; returns R ((rows - rank(A_e)) x
// A_kept.cols()). With no eliminated columns, R = A_kept.
Eigen::MatrixXd schurComplementSqrt(const Eigen::MatrixXd& A_eliminated, const Eigen::MatrixXd& A_kept,
                                    double absolute_level);

}  // namespace obscal
