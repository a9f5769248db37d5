// The weak zero-mean priors of the sliding window's nuisance states (sliding_window.h): on the
// biases of each segment's first IMU keyframe and on the odometry's scale. Each keeps its block
// regular when the motion leaves it undetermined, without information the data would contradict.
#pragma once

#include <array>
#include <memory>

#include <ceres/sized_cost_function.h>

#include <Eigen/Core>

#include "obscal/observability/pose_sensor_systems.h"  // OdometryScalePrior

namespace obscal::detail {

// A weak prior on the first IMU keyframe's biases, at zero with the standard deviations below: a
// MEMS IMU's biases are well inside them, so the prior adds no information the data would
// contradict, but it fixes the biases' scale when the motion leaves them unobservable (at rest, an
// accelerometer bias and a gravity tilt are one direction), which keeps the normal equations
// regular without touching the calibration. Each segment of IMU data (the first, and every one
// after a gap) starts with it.
constexpr double kGyroBiasPriorSigma = 0.1;    // rad/s
constexpr double kAccelBiasPriorSigma = 1.0;   // m/s^2

// r_i = x_i / sigma_i: a zero-mean prior on an N-vector block. Written here rather than
// ceres::NormalPrior, whose Eigen members are allocated inside libceres and freed in this library:
// with Debian's libceres the two disagree on Eigen's aligned allocation under the sanitizers
// (AddressSanitizer reports a heap-buffer-overflow in the destructor).
template <int N>
class ZeroPriorCost final : public ceres::SizedCostFunction<N, N> {
 public:
  explicit ZeroPriorCost(const std::array<double, N>& sigmas) : sigmas_(sigmas) {}
  bool Evaluate(const double* const* parameters, double* residuals, double** jacobians) const override {
    for (int i = 0; i < N; ++i) residuals[i] = parameters[0][i] / sigmas_[i];
    if (jacobians && jacobians[0]) {
      Eigen::Map<Eigen::Matrix<double, N, N, Eigen::RowMajor>> J(jacobians[0]);
      J.setZero();
      for (int i = 0; i < N; ++i) J(i, i) = 1.0 / sigmas_[i];
    }
    return true;
  }

 private:
  std::array<double, N> sigmas_;
};

// On the biases (b_gyro, b_accel).
inline std::shared_ptr<ceres::CostFunction> biasPrior() {
  return std::make_shared<ZeroPriorCost<6>>(std::array<double, 6>{kGyroBiasPriorSigma, kGyroBiasPriorSigma,
                                                                  kGyroBiasPriorSigma, kAccelBiasPriorSigma,
                                                                  kAccelBiasPriorSigma, kAccelBiasPriorSigma});
}

// A weak prior on the odometry's scale error (a, b) of s = 1 + a + b tau (D33; OdometryScalePrior,
// shared with the degeneracy checker): an odometry's scale is within 20 % and drifts by less than
// 20 % a minute, so the prior adds nothing the data would contradict, but it keeps the scale
// regular when the body does not translate (then the increments carry no scale information and it
// is held here, touching nothing else).
inline std::shared_ptr<ceres::CostFunction> odometryScalePrior() {
  return std::make_shared<ZeroPriorCost<2>>(
      std::array<double, 2>{OdometryScalePrior::kErrorSigma, OdometryScalePrior::kDriftSigmaPerMin});
}
}  // namespace obscal::detail
