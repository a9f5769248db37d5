// Holds the structurally unobservable calibration directions at their prior (docs/derivations.md (D41)).
//
// r_i = w n_i^T S^-1 (x [-] x_prior) for each null direction n_i (unit, in the tolerance-scaled
// calibration tangent of calibration_gate.h), with w = kPinWeight: the direction is pinned to
// 1/kPinWeight of its tolerance, while every observable direction stays free. Blocks: the
// extrinsic (7, SE(3)) or lever arm (3), then tau (1). Never part of a marginalisation prior or of
// the information the gate reads, so a pinned direction is never mistaken for an observed one.
#pragma once

#include <vector>

#include <ceres/cost_function.h>

#include <Eigen/Core>

#include "factor.h"

namespace obscal::detail {

constexpr double kPinWeight = 1e3;

class CalibrationPinCost final : public ceres::CostFunction {
 public:
  CalibrationPinCost(std::vector<Block> blocks, std::vector<std::vector<double>> prior,
                     const std::vector<Eigen::VectorXd>& null_directions, const Eigen::VectorXd& scale);
  bool Evaluate(const double* const* parameters, double* residuals, double** jacobians) const override;

 private:
  std::vector<Block> blocks_;
  std::vector<std::vector<double>> prior_;
  Eigen::MatrixXd W_;  // rows w n_i^T S^-1
};

}  // namespace obscal::detail
