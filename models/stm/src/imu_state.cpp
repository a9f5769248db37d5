#include "obscal/stm/imu_state.h"

namespace obscal {

Eigen::Vector3d standardGravity() { return Eigen::Vector3d(0.0, 0.0, -9.80665); }

ImuState ImuState::plus(const ImuErrorVector& delta) const {
  ImuState out;
  out.X_ab = X_ab.plus(delta.head<9>());
  out.b_gyro = b_gyro + delta.segment<3>(ImuIndex::kBiasGyro);
  out.b_accel = b_accel + delta.segment<3>(ImuIndex::kBiasAccel);
  return out;
}

ImuErrorVector ImuState::minus(const ImuState& xbar) const {
  ImuErrorVector d;
  d.head<9>() = X_ab.minus(xbar.X_ab);
  d.segment<3>(ImuIndex::kBiasGyro) = b_gyro - xbar.b_gyro;
  d.segment<3>(ImuIndex::kBiasAccel) = b_accel - xbar.b_accel;
  return d;
}

}  // namespace obscal
