#include "obscal/observability/block_verdict.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include "obscal/core/errors.h"

namespace obscal {
namespace {

// The block's unobservable directions (columns, orthonormal): header, first item.
Eigen::MatrixXd unobservableBasis(const Eigen::MatrixXd& null_rows, double null_share) {
  const Eigen::Index n = null_rows.rows();
  if (null_rows.cols() == 0) return Eigen::MatrixXd(n, 0);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(null_rows, Eigen::ComputeFullU);
  int count = 0;
  while (count < svd.singularValues().size() && svd.singularValues()(count) > null_share) ++count;
  return svd.matrixU().leftCols(count);
}

// Eigen-directions of the covariance on the complement of `unobservable` above one tolerance.
std::vector<WeakDirection> weakDirections(const Eigen::MatrixXd& unobservable, const Eigen::MatrixXd& covariance,
                                          double tolerance) {
  const Eigen::Index n = covariance.rows();
  const Eigen::JacobiSVD<Eigen::MatrixXd> full(
      unobservable.cols() > 0 ? unobservable : Eigen::MatrixXd(Eigen::MatrixXd::Zero(n, 1)), Eigen::ComputeFullU);
  const Eigen::MatrixXd complement = full.matrixU().rightCols(n - unobservable.cols());
  std::vector<WeakDirection> weak;
  if (complement.cols() == 0) return weak;
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(complement.transpose() * covariance * complement);
  for (Eigen::Index j = eig.eigenvalues().size() - 1; j >= 0; --j) {
    const double sd = std::sqrt(std::max(eig.eigenvalues()(j), 0.0));
    if (sd <= 1.0) continue;
    weak.push_back({canonicalSign((complement * eig.eigenvectors().col(j)).normalized()), sd * tolerance});
  }
  return weak;
}

// Unit axes whose finite standard deviation exceeds the tolerance, largest first.
std::vector<WeakDirection> weakAxes(const Eigen::VectorXd& standard_deviation, double tolerance) {
  std::vector<WeakDirection> weak;
  const Eigen::Index n = standard_deviation.size();
  for (Eigen::Index i = 0; i < n; ++i) {
    const double sd = standard_deviation(i);
    if (std::isfinite(sd) && sd > tolerance) weak.push_back({Eigen::VectorXd::Unit(n, i), sd});
  }
  std::stable_sort(weak.begin(), weak.end(), [](const WeakDirection& a, const WeakDirection& b) {
    return a.standard_deviation > b.standard_deviation;
  });
  return weak;
}

}  // namespace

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

Eigen::VectorXd canonicalSign(const Eigen::VectorXd& direction) {
  Eigen::Index i = 0;
  direction.cwiseAbs().maxCoeff(&i);
  return direction(i) < 0.0 ? Eigen::VectorXd(-direction) : direction;
}

CalibrationBlockReport reportBlock(CalibrationBlock block, double tolerance, const Eigen::MatrixXd& null_rows,
                                   const Eigen::MatrixXd& covariance, const BlockCriterion& criterion) {
  const Eigen::Index n = covariance.rows();
  if (covariance.cols() != n || null_rows.rows() != n || n == 0) {
    throw InvalidArgument("reportBlock: the covariance must be square and the null rows must have as many rows");
  }
  if (!(tolerance > 0.0)) throw InvalidArgument("reportBlock: the tolerance must be positive");
  CalibrationBlockReport report;
  report.block = block;
  report.tolerance = tolerance;

  const Eigen::MatrixXd unobservable = unobservableBasis(null_rows, criterion.null_share);
  for (Eigen::Index j = 0; j < unobservable.cols(); ++j) {
    report.unobservable_directions.push_back(canonicalSign(unobservable.col(j)));
  }
  report.standard_deviation.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const bool unbounded = unobservable.cols() > 0 && unobservable.row(i).norm() > criterion.axis_share;
    report.standard_deviation(i) = unbounded ? std::numeric_limits<double>::infinity()
                                             : std::sqrt(std::max(covariance(i, i), 0.0)) * tolerance;
  }
  report.weak_directions = criterion.weak == BlockCriterion::Weak::kDirections
                               ? weakDirections(unobservable, covariance, tolerance)
                               : weakAxes(report.standard_deviation, tolerance);
  report.verdict = !report.unobservable_directions.empty() ? Verdict::kUnobservable
                   : !report.weak_directions.empty()         ? Verdict::kWeaklyObservable
                                                             : Verdict::kObservable;
  return report;
}

}  // namespace obscal
