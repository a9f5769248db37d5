// Assertions that compare a numerical nullspace with analytic null vectors.
#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/SVD>
#include <gtest/gtest.h>

#include "obscal/observability/observability_analysis.h"
#include "obscal/observability/observability_system.h"

namespace obscal::test {

// |O n| relative to |O| |n|: zero (to rounding) iff n is an exact null vector of the stacked M_k.
inline double relativeResidual(const ObservabilitySystem& system, const Eigen::VectorXd& n) {
  const Eigen::MatrixXd W = system.row_sigma.cwiseInverse().asDiagonal() * system.matrix;
  return (W * n).norm() / (W.norm() * n.norm());
}

// Distance of a physical vector from the numerical nullspace, in unit-scaled coordinates (0..1).
inline double distanceFromNullspace(const ObservabilityAnalysis& analysis, const Eigen::VectorXd& n_physical) {
  const Eigen::VectorXd n = n_physical.cwiseQuotient(analysis.column_scale);
  const Eigen::VectorXd projected = analysis.nullspace * (analysis.nullspace.transpose() * n);
  return (n - projected).norm() / n.norm();
}

inline int spanDimension(const std::vector<Eigen::VectorXd>& vectors, const Eigen::VectorXd& scale) {
  if (vectors.empty()) return 0;
  Eigen::MatrixXd M(scale.size(), static_cast<Eigen::Index>(vectors.size()));
  for (std::size_t j = 0; j < vectors.size(); ++j) {
    M.col(static_cast<Eigen::Index>(j)) = vectors[j].cwiseQuotient(scale).normalized();
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(M);
  int r = 0;
  for (Eigen::Index i = 0; i < svd.singularValues().size(); ++i) r += svd.singularValues()(i) > 1e-8 ? 1 : 0;
  return r;
}

// The nullspace equals span(expected): each expected vector is exactly null and lies in the
// numerical nullspace, and the dimensions agree.
inline void expectNullspaceIsSpan(const ObservabilitySystem& system, const ObservabilityAnalysis& analysis,
                                  const std::vector<Eigen::VectorXd>& expected) {
  for (std::size_t j = 0; j < expected.size(); ++j) {
    EXPECT_LT(relativeResidual(system, expected[j]), 1e-12) << "expected vector " << j << " is not null: "
                                                            << expected[j].transpose();
    EXPECT_LT(distanceFromNullspace(analysis, expected[j]), 1e-7)
        << "expected vector " << j << " is not in the numerical nullspace: " << expected[j].transpose();
  }
  EXPECT_EQ(analysis.nullity, spanDimension(expected, analysis.column_scale))
      << "normalised singular values: " << analysis.normalized_singular_values.transpose();
}

}  // namespace obscal::test
