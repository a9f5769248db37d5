#include "obscal/observability/observability_analysis.h"

#include <cmath>
#include <string>

#include <Eigen/SVD>

#include "obscal/core/errors.h"
#include "obscal/core/schur_complement.h"

namespace obscal {
namespace {

// Right singular vectors with sigma <= level, together with the directions the rows cannot reach
// (cols > rows): an orthonormal nullspace basis.
Eigen::MatrixXd nullBasis(const Eigen::JacobiSVD<Eigen::MatrixXd>& svd, double absolute_level, int* rank) {
  const Eigen::VectorXd& s = svd.singularValues();
  int r = 0;
  while (r < s.size() && s(r) > absolute_level) ++r;
  *rank = r;
  const Eigen::MatrixXd& V = svd.matrixV();
  return V.rightCols(V.cols() - r);
}

struct CalibrationMarginal {
  std::vector<int> columns;         // calibration columns of the system, in block order
  Eigen::MatrixXd null_basis;       // calibration-space nullspace of Lambda_c (unit-scaled)
  Eigen::MatrixXd covariance;       // pseudo-inverse of Lambda_c on its range (unit-scaled)
};

// Schur complement of the nuisance columns in square-root form (header, step 3).
CalibrationMarginal marginaliseNuisance(const Eigen::MatrixXd& A, const ObservabilitySystem& system,
                                        double absolute_level) {
  CalibrationMarginal marginal;
  std::vector<int> nuisance;
  for (const ParameterBlock& block : system.blocks) {
    std::vector<int>& target = block.calibration ? marginal.columns : nuisance;
    for (int i = 0; i < block.size; ++i) target.push_back(block.offset + i);
  }
  const Eigen::Index m = A.rows();
  const Eigen::Index nc = static_cast<Eigen::Index>(marginal.columns.size());
  Eigen::MatrixXd Ac(m, nc);
  for (Eigen::Index j = 0; j < nc; ++j) Ac.col(j) = A.col(marginal.columns[static_cast<std::size_t>(j)]);

  Eigen::MatrixXd An(m, static_cast<Eigen::Index>(nuisance.size()));
  for (Eigen::Index j = 0; j < An.cols(); ++j) An.col(j) = A.col(nuisance[static_cast<std::size_t>(j)]);
  const Eigen::MatrixXd Ac_perp = schurComplementSqrt(An, Ac, absolute_level);
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(Ac_perp, Eigen::ComputeFullV);
  int rank = 0;
  marginal.null_basis = nullBasis(svd, absolute_level, &rank);
  const Eigen::MatrixXd V_range = svd.matrixV().leftCols(rank);
  const Eigen::VectorXd inv_s2 = svd.singularValues().head(rank).array().square().inverse();
  marginal.covariance = V_range * inv_s2.asDiagonal() * V_range.transpose();
  return marginal;
}

}  // namespace

void RankCriterion::validate() const {
  if (!std::isfinite(data_precision) || data_precision <= 0.0 || data_precision >= 1.0) {
    throw InvalidArgument("RankCriterion: data_precision must be in (0, 1), got " + std::to_string(data_precision));
  }
}

Eigen::MatrixXd ObservabilityAnalysis::physicalNullspace() const {
  Eigen::MatrixXd N = column_scale.asDiagonal() * nullspace;
  for (Eigen::Index j = 0; j < N.cols(); ++j) N.col(j).normalize();
  return N;
}

const CalibrationBlockReport* ObservabilityAnalysis::findBlock(CalibrationBlock block) const {
  for (const CalibrationBlockReport& report : blocks) {
    if (report.block == block) return &report;
  }
  return nullptr;
}

bool ObservabilityAnalysis::allObservable() const {
  for (const CalibrationBlockReport& report : blocks) {
    if (report.verdict != Verdict::kObservable) return false;
  }
  return true;
}

ObservabilityAnalysis analyseObservability(const ObservabilitySystem& system, const ParameterTolerances& tolerances,
                                           const RankCriterion& criterion) {
  system.validate();
  tolerances.validate();
  criterion.validate();

  ObservabilityAnalysis analysis;
  analysis.column_scale = system.columnScale(tolerances);
  const Eigen::MatrixXd A =
      system.row_sigma.cwiseInverse().asDiagonal() * system.matrix * analysis.column_scale.asDiagonal();

  Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeFullV);
  analysis.singular_values = svd.singularValues();
  const double s_max = analysis.singular_values.size() > 0 ? analysis.singular_values(0) : 0.0;
  analysis.normalized_singular_values =
      s_max > 0.0 ? Eigen::VectorXd(analysis.singular_values / s_max) : Eigen::VectorXd::Zero(analysis.singular_values.size());
  analysis.structural_level = criterion.data_precision;
  const double absolute_level = criterion.data_precision * s_max;
  analysis.nullspace = nullBasis(svd, absolute_level, &analysis.rank);
  analysis.nullity = static_cast<int>(analysis.nullspace.cols());

  const CalibrationMarginal marginal = marginaliseNuisance(A, system, absolute_level);
  int calibration_offset = 0;
  for (const ParameterBlock& block : system.blocks) {
    if (!block.calibration) continue;
    const Eigen::MatrixXd null_rows = marginal.null_basis.middleRows(calibration_offset, block.size);
    const Eigen::MatrixXd covariance =
        marginal.covariance.block(calibration_offset, calibration_offset, block.size, block.size);
    analysis.blocks.push_back(
        reportBlock(*block.calibration, tolerances.scale(block.kind), null_rows, covariance, kStructuralCriterion));
    calibration_offset += block.size;
  }
  return analysis;
}

}  // namespace obscal
