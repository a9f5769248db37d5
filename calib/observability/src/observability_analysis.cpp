#include "obscal/observability/observability_analysis.h"

#include <cmath>
#include <limits>
#include <string>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <Eigen/SVD>

#include "obscal/core/errors.h"

namespace obscal {
namespace {

// A direction belongs to a block's unobservable part when the projection of the (orthonormal)
// calibration nullspace onto the block has a singular value above this; a rounding-level component
// (~1e-15) of an exactly orthogonal null direction must not count.
constexpr double kBlockComponentThreshold = 1e-6;

// A direction and its negative are the same direction; report the one whose largest component is
// positive, so that outputs are reproducible.
Eigen::VectorXd canonicalSign(const Eigen::VectorXd& d) {
  Eigen::Index i = 0;
  d.cwiseAbs().maxCoeff(&i);
  return d(i) < 0.0 ? Eigen::VectorXd(-d) : d;
}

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

  Eigen::MatrixXd Ac_perp = Ac;
  if (!nuisance.empty()) {
    Eigen::MatrixXd An(m, static_cast<Eigen::Index>(nuisance.size()));
    for (Eigen::Index j = 0; j < An.cols(); ++j) An.col(j) = A.col(nuisance[static_cast<std::size_t>(j)]);
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(An);
    const double max_pivot = qr.maxPivot();
    qr.setThreshold(max_pivot > 0.0 ? absolute_level / max_pivot : 1.0);
    const Eigen::Index r = qr.rank();
    // Q^T Ac: its first r rows are Ac's component in range(An); the rest is Ac_perp in Q's basis.
    const Eigen::MatrixXd QtAc = qr.householderQ().adjoint() * Ac;
    Ac_perp = QtAc.bottomRows(m - r);
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(Ac_perp, Eigen::ComputeFullV);
  int rank = 0;
  marginal.null_basis = nullBasis(svd, absolute_level, &rank);
  const Eigen::MatrixXd V_range = svd.matrixV().leftCols(rank);
  const Eigen::VectorXd inv_s2 = svd.singularValues().head(rank).array().square().inverse();
  marginal.covariance = V_range * inv_s2.asDiagonal() * V_range.transpose();
  return marginal;
}

CalibrationBlockReport reportBlock(const ParameterBlock& block, int calibration_offset, const CalibrationMarginal& marginal,
                                   double scale) {
  CalibrationBlockReport report;
  report.block = *block.calibration;
  report.tolerance = scale;
  const int n = block.size;

  // Unobservable part of the block: range of the block rows of the calibration nullspace.
  Eigen::MatrixXd unobservable(n, 0);
  if (marginal.null_basis.cols() > 0) {
    const Eigen::MatrixXd P = marginal.null_basis.middleRows(calibration_offset, n);
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(P, Eigen::ComputeFullU);
    int count = 0;
    while (count < svd.singularValues().size() && svd.singularValues()(count) > kBlockComponentThreshold) ++count;
    unobservable = svd.matrixU().leftCols(count);
  }
  for (Eigen::Index j = 0; j < unobservable.cols(); ++j) {
    report.unobservable_directions.push_back(canonicalSign(unobservable.col(j)));
  }

  const Eigen::MatrixXd cov = marginal.covariance.block(calibration_offset, calibration_offset, n, n);
  report.standard_deviation.resize(n);
  for (int i = 0; i < n; ++i) {
    const bool touches_null = unobservable.cols() > 0 && unobservable.row(i).norm() > kBlockComponentThreshold;
    report.standard_deviation(i) =
        touches_null ? std::numeric_limits<double>::infinity() : std::sqrt(std::max(cov(i, i), 0.0)) * scale;
  }

  // Weak directions: on the estimable complement, eigenvectors of the covariance above one tolerance
  // (the covariance is in tolerance units, so the threshold is 1).
  Eigen::MatrixXd complement;
  {
    Eigen::JacobiSVD<Eigen::MatrixXd> full(unobservable.cols() > 0 ? unobservable : Eigen::MatrixXd::Zero(n, 1),
                                           Eigen::ComputeFullU);
    complement = full.matrixU().rightCols(n - unobservable.cols());
  }
  if (complement.cols() > 0) {
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(complement.transpose() * cov * complement);
    for (Eigen::Index j = eig.eigenvalues().size() - 1; j >= 0; --j) {
      const double sd = std::sqrt(std::max(eig.eigenvalues()(j), 0.0));
      if (sd <= 1.0) continue;
      WeakDirection weak;
      weak.direction = canonicalSign((complement * eig.eigenvectors().col(j)).normalized());
      weak.standard_deviation = sd * scale;
      report.weak_directions.push_back(weak);
    }
  }
  report.verdict = !report.unobservable_directions.empty() ? Verdict::kUnobservable
                   : !report.weak_directions.empty()         ? Verdict::kWeaklyObservable
                                                             : Verdict::kObservable;
  return report;
}

}  // namespace

void RankCriterion::validate() const {
  if (!std::isfinite(data_precision) || data_precision <= 0.0 || data_precision >= 1.0) {
    throw InvalidArgument("RankCriterion: data_precision must be in (0, 1), got " + std::to_string(data_precision));
  }
}

std::string verdictName(Verdict verdict) {
  switch (verdict) {
    case Verdict::kObservable:
      return "observable";
    case Verdict::kWeaklyObservable:
      return "weakly_observable";
    case Verdict::kUnobservable:
      return "unobservable";
  }
  throw InvalidArgument("verdictName: unknown verdict");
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
    analysis.blocks.push_back(reportBlock(block, calibration_offset, marginal, tolerances.scale(block.kind)));
    calibration_offset += block.size;
  }
  return analysis;
}

}  // namespace obscal
