#include "obscal/observability/observability_system.h"

#include <set>
#include <string>

#include "obscal/core/errors.h"

namespace obscal {

void ObservabilitySystem::validate() const {
  if (!matrix.allFinite()) throw InvalidArgument("ObservabilitySystem: the matrix has a non-finite entry");
  if (row_sigma.size() != matrix.rows()) {
    throw InvalidArgument("ObservabilitySystem: " + std::to_string(row_sigma.size()) + " row sigmas for " +
                          std::to_string(matrix.rows()) + " rows");
  }
  for (Eigen::Index i = 0; i < row_sigma.size(); ++i) {
    if (!std::isfinite(row_sigma(i)) || row_sigma(i) <= 0.0) {
      throw InvalidArgument("ObservabilitySystem: row sigma " + std::to_string(i) + " must be finite and > 0");
    }
  }
  int next = 0;
  std::set<CalibrationBlock> seen;
  for (const ParameterBlock& block : blocks) {
    if (block.offset != next || block.size <= 0) {
      throw InvalidArgument("ObservabilitySystem: block '" + block.name + "' does not follow the previous one");
    }
    next += block.size;
    if (block.calibration && !seen.insert(*block.calibration).second) {
      throw InvalidArgument("ObservabilitySystem: calibration block '" + block.name + "' appears twice");
    }
  }
  if (next != matrix.cols()) {
    throw InvalidArgument("ObservabilitySystem: blocks cover " + std::to_string(next) + " of " +
                          std::to_string(matrix.cols()) + " columns");
  }
}

const ParameterBlock* ObservabilitySystem::findCalibrationBlock(CalibrationBlock which) const {
  for (const ParameterBlock& block : blocks) {
    if (block.calibration == which) return &block;
  }
  return nullptr;
}

Eigen::VectorXd ObservabilitySystem::columnScale(const ParameterTolerances& tolerances) const {
  Eigen::VectorXd scale(matrix.cols());
  for (const ParameterBlock& block : blocks) {
    scale.segment(block.offset, block.size).setConstant(tolerances.scale(block.kind));
  }
  return scale;
}

}  // namespace obscal
