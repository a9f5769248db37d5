// Rank, nullspace and calibration verdicts of an ObservabilitySystem.
//
// Method (docs/observability.md "Rank criterion"):
//   1. Whiten and unit-scale: A = diag(1/row_sigma) O diag(scale), scale = the user tolerances
//      (parameters.h). A's entries are "measurement change in noise sigmas per tolerance of the
//      parameter", so its singular values compare across data sets and units.
//   2. Structural nullity (noise-independent): sigma_i(A) <= data_precision * sigma_max(A), with
//      data_precision the relative precision of the nominal data (RankCriterion). The nullspace is
//      spanned by the corresponding right singular vectors (plus the columns beyond the row count).
//   3. Fisher information F = A^T A. Marginalise the nuisance states by the Schur complement
//      Lambda_c = F_cc - F_cn F_nn^+ F_nc, computed in square-root form without forming F: Lambda_c =
//      Ac_perp^T Ac_perp with Ac_perp the calibration columns projected off the (rank-revealing QR)
//      range of the nuisance columns. The unobservable calibration subspace is Lambda_c's structural
//      null space; it equals the calibration part of the full nullspace.
//   4. Per calibration block: the unobservable directions are an orthonormal basis of the block's part
//      of that subspace (unit vectors, body frame). On the rest of the block the posterior covariance
//      is the pseudo-inverse of Lambda_c (exact for estimable directions, i.e. the unobservable
//      directions held at their prior). Directions whose standard deviation exceeds the tolerance are
//      weak. Verdict: unobservable if the block has an unobservable direction, else weakly
//      observable if it has a weak one, else observable: block_verdict.h with kStructuralCriterion.
// Standard deviations are in physical units (rad, m, s). An axis that has a component along an
// unobservable direction has an infinite standard deviation.
//
// Errors: InvalidArgument from ObservabilitySystem::validate, ParameterTolerances::validate and
// RankCriterion::validate.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "obscal/observability/block_verdict.h"
#include "obscal/observability/observability_system.h"
#include "obscal/observability/parameters.h"

namespace obscal {

// data_precision: relative precision of the numbers the matrix is built from. Default 1e-10: double
// round-off (1e-16) amplified by the finite differences and interpolation that produce velocities
// from poses (a few digits), with margin; structurally null singular values of exact motions come
// out near 1e-15, while real motion that is merely poor stays far above it. Data rounded to fewer
// digits (e.g. a file with 6 decimals) should pass its own precision. Must be in (0, 1).
struct RankCriterion {
  double data_precision = 1e-10;
  void validate() const;
};

struct ObservabilityAnalysis {
  Eigen::VectorXd column_scale;
  Eigen::VectorXd singular_values;             // of A, descending (min(rows, cols) of them)
  Eigen::VectorXd normalized_singular_values;  // singular_values / max (zeros if A == 0)
  double structural_level = 0.0;               // relative: data_precision
  int rank = 0;
  int nullity = 0;
  Eigen::MatrixXd nullspace;  // cols x nullity, orthonormal columns in unit-scaled coordinates
  std::vector<CalibrationBlockReport> blocks;  // in the order of the system's calibration blocks

  // diag(scale) * nullspace with each column normalised: the null directions in physical units.
  Eigen::MatrixXd physicalNullspace() const;
  const CalibrationBlockReport* findBlock(CalibrationBlock block) const;
  // True when every calibration block is observable.
  bool allObservable() const;
};

ObservabilityAnalysis analyseObservability(const ObservabilitySystem& system, const ParameterTolerances& tolerances,
                                           const RankCriterion& criterion = RankCriterion());

}  // namespace obscal
