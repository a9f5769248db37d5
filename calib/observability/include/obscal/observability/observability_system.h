// A linearised observability problem: the stacked observability matrix O = [C_k Phi(t_k, t_0)]_k
// (docs/derivations.md (D46)), the noise standard deviation of each of its rows, and its column layout.
//
// Contract (checked by validate(), which throws InvalidArgument naming the problem)
//   matrix is rows x cols and finite; row_sigma has one entry > 0 per row; blocks tile the columns
//   0..cols-1 in order without gaps; every CalibrationBlock appears at most once.
// The whitened, unit-scaled matrix diag(1/row_sigma) O diag(scale) (scale from
// ParameterTolerances::scale of each column's kind) is what the analysis decomposes; its Gram matrix
// is the Fisher information of the parameters in tolerance units.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "obscal/observability/parameters.h"

namespace obscal {

struct ObservabilitySystem {
  Eigen::MatrixXd matrix;
  Eigen::VectorXd row_sigma;
  std::vector<ParameterBlock> blocks;

  void validate() const;
  const ParameterBlock* findCalibrationBlock(CalibrationBlock block) const;
  Eigen::VectorXd columnScale(const ParameterTolerances& tolerances) const;
};

}  // namespace obscal
