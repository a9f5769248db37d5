#include "obscal/calib/calibration_gate.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include "obscal/core/errors.h"

namespace obscal {
namespace {

struct BlockLayout {
  CalibrationBlock block;
  int offset;
  int size;
  double tolerance;
};

std::vector<BlockLayout> layoutFor(GlobalSensorKind kind, const ParameterTolerances& t) {
  if (kind == GlobalSensorKind::kPose) {
    return {{CalibrationBlock::kExtrinsicRotation, 0, 3, t.rotation_rad},
            {CalibrationBlock::kExtrinsicTranslation, 3, 3, t.translation_m},
            {CalibrationBlock::kTimeOffset, 6, 1, t.time_s}};
  }
  return {{CalibrationBlock::kExtrinsicTranslation, 0, 3, t.translation_m},
          {CalibrationBlock::kTimeOffset, 3, 1, t.time_s}};
}

// Orthonormal basis of the span of unit `vectors`: the left singular vectors with singular value
// above kIndependentShare of the largest. The analytic directions come from axes and velocities
// estimated on noisy data, so directions that are the same in theory differ by ~1e-3; only a
// clearly independent component makes another dimension.
constexpr double kIndependentShare = 0.1;
std::vector<Eigen::VectorXd> orthonormalBasis(const std::vector<Eigen::VectorXd>& vectors, int n) {
  if (vectors.empty()) return {};
  Eigen::MatrixXd M(n, static_cast<Eigen::Index>(vectors.size()));
  for (std::size_t k = 0; k < vectors.size(); ++k) M.col(static_cast<Eigen::Index>(k)) = vectors[k];
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(M, Eigen::ComputeThinU);
  std::vector<Eigen::VectorXd> basis;
  const double top = svd.singularValues()(0);
  for (int k = 0; k < svd.singularValues().size(); ++k) {
    if (svd.singularValues()(k) > kIndependentShare * top) basis.push_back(svd.matrixU().col(k));
  }
  return basis;
}

}  // namespace

bool CalibrationEstimate::allTrusted() const {
  if (!valid) return false;
  return std::all_of(parameters.begin(), parameters.end(), [](const ParameterReport& p) { return p.trusted; });
}

const ParameterReport* CalibrationEstimate::find(CalibrationBlock block) const {
  for (const ParameterReport& p : parameters) {
    if (p.block == block) return &p;
  }
  return nullptr;
}

GateResult applyObservabilityGate(const Eigen::MatrixXd& information, const std::vector<NullDirection>& analytic,
                                  GlobalSensorKind kind, const ParameterTolerances& tolerances,
                                  int calibration_column) {
  const std::vector<BlockLayout> layout = layoutFor(kind, tolerances);
  const int n = layout.back().offset + layout.back().size;
  if (information.rows() != n || information.cols() != n || !information.allFinite()) {
    throw InvalidArgument("applyObservabilityGate: information must be a finite " + std::to_string(n) + "x" +
                          std::to_string(n) + " matrix");
  }
  GateResult out;
  out.scale.resize(n);
  for (const BlockLayout& b : layout) out.scale.segment(b.offset, b.size).setConstant(b.tolerance);

  // Unobservable subspace: analytic directions of the motion classes, then numerical nullity.
  std::vector<Eigen::VectorXd> candidates;
  std::vector<const NullDirection*> sources;
  for (const NullDirection& d : analytic) {
    if (d.vector.size() < calibration_column + n) continue;
    const Eigen::VectorXd part = d.vector.segment(calibration_column, n).cwiseQuotient(out.scale);
    if (part.norm() < 1e-9) continue;  // a direction of the nuisance states only
    candidates.push_back(part.normalized());
    sources.push_back(&d);
  }
  const Eigen::MatrixXd scaled = out.scale.asDiagonal() * information * out.scale.asDiagonal();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (scaled + scaled.transpose()));
  const double lambda_max = std::max(eig.eigenvalues().maxCoeff(), 0.0);
  for (int i = 0; i < n; ++i) {
    if (lambda_max <= 0.0 || eig.eigenvalues()(i) <= kNullRelativeLevel * lambda_max) {
      candidates.push_back(eig.eigenvectors().col(i));
      sources.push_back(nullptr);
    }
  }
  out.held_directions = orthonormalBasis(candidates, n);

  // Covariance on the complement: pseudo-inverse of P I_s P with P the projector off the held span.
  Eigen::MatrixXd P = Eigen::MatrixXd::Identity(n, n);
  for (const Eigen::VectorXd& v : out.held_directions) P -= v * v.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> projected(P * scaled * P);
  const double projected_max = std::max(projected.eigenvalues().maxCoeff(), 0.0);
  Eigen::MatrixXd scaled_cov = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    const double lambda = projected.eigenvalues()(i);
    const Eigen::VectorXd u = projected.eigenvectors().col(i);
    const bool in_held = (P * u).norm() < 0.5;
    if (in_held || lambda <= kNullRelativeLevel * projected_max) continue;
    scaled_cov += u * u.transpose() / lambda;
  }
  out.covariance = out.scale.asDiagonal() * scaled_cov * out.scale.asDiagonal();

  // Per block, the shared verdict rule on the held span and the covariance in tolerance units.
  Eigen::MatrixXd held(n, static_cast<Eigen::Index>(out.held_directions.size()));
  for (std::size_t k = 0; k < out.held_directions.size(); ++k) {
    held.col(static_cast<Eigen::Index>(k)) = out.held_directions[k];
  }
  for (const BlockLayout& b : layout) {
    const CalibrationBlockReport verdict =
        reportBlock(b.block, b.tolerance, held.middleRows(b.offset, b.size),
                    scaled_cov.block(b.offset, b.offset, b.size, b.size), kEstimatedCriterion);
    ParameterReport report;
    report.block = b.block;
    report.offset = b.offset;
    report.tolerance = b.tolerance;
    report.verdict = verdict.verdict;
    report.trusted = verdict.verdict == Verdict::kObservable;
    report.stddev = verdict.standard_deviation;
    report.unobservable_directions = verdict.unobservable_directions;
    if (verdict.verdict == Verdict::kUnobservable) {
      // The causes: every analytic direction with a share in this block.
      for (std::size_t k = 0; k < candidates.size(); ++k) {
        if (sources[k] && candidates[k].segment(b.offset, b.size).norm() >= kEstimatedCriterion.null_share) {
          report.unobservable_causes.push_back(*sources[k]);
        }
      }
    } else {
      report.weak_axes = verdict.weak_directions;
    }
    for (int a = 0; a < b.size; ++a) {
      if (std::isinf(report.stddev(a))) out.covariance(b.offset + a, b.offset + a) = report.stddev(a);
    }
    out.parameters.push_back(report);
  }
  return out;
}

}  // namespace obscal
