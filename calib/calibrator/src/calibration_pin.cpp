#include "calibration_pin.h"

namespace obscal::detail {

CalibrationPinCost::CalibrationPinCost(std::vector<Block> blocks, std::vector<std::vector<double>> prior,
                                       const std::vector<Eigen::VectorXd>& null_directions,
                                       const Eigen::VectorXd& scale)
    : blocks_(std::move(blocks)), prior_(std::move(prior)), W_(null_directions.size(), scale.size()) {
  for (std::size_t i = 0; i < null_directions.size(); ++i) {
    W_.row(static_cast<Eigen::Index>(i)) = kPinWeight * null_directions[i].cwiseQuotient(scale).transpose();
  }
  set_num_residuals(static_cast<int>(null_directions.size()));
  for (const Block& b : blocks_) mutable_parameter_block_sizes()->push_back(b.ambient_size);
}

bool CalibrationPinCost::Evaluate(const double* const* parameters, double* residuals, double** jacobians) const {
  Eigen::Map<Eigen::VectorXd> r(residuals, num_residuals());
  r.setZero();
  int col = 0;
  for (std::size_t k = 0; k < blocks_.size(); ++k) {
    const Block& b = blocks_[k];
    r += W_.middleCols(col, b.tangent_size) * blockDelta(b, parameters[k], prior_[k].data());
    if (jacobians && jacobians[k]) writeLinearJacobian(b, W_.middleCols(col, b.tangent_size), parameters[k], jacobians[k]);
    col += b.tangent_size;
  }
  return true;
}

}  // namespace obscal::detail
