// The closed-form curve behind a Motion: a rotation curve and a translation curve, each returning
// its value with exact first and second time derivatives at s seconds after the start.
#pragma once

#include <functional>

#include <Eigen/Core>

#include "obscal/core/so3.h"

namespace obscal {
namespace simulation {
namespace detail {

struct RotationState {
  SO3 C_ab;
  Eigen::Vector3d omega_ba_b = Eigen::Vector3d::Zero();
  Eigen::Vector3d alpha_ba_b = Eigen::Vector3d::Zero();
};

struct TranslationState {
  Eigen::Vector3d r_ba_a = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_ba_a = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_ba_a = Eigen::Vector3d::Zero();
};

// Rotation Exp(theta k) about a fixed unit axis k: omega = theta' k, alpha = theta'' k (k commutes
// with Exp(theta k), so C^T dC/dt = theta' k^x).
RotationState axisRotation(const Eigen::Vector3d& k, double theta, double theta_rate, double theta_accel);

// The product C_A C_B of two rotation curves with its body rates:
//   omega = C_B^T omega_A + omega_B   (from C^T dC/dt = C_B^T (omega_A)^x C_B + (omega_B)^x),
//   alpha = C_B^T alpha_A - omega_B x (C_B^T omega_A) + alpha_B   (its time derivative, using
//           d(C_B^T)/dt = -(omega_B)^x C_B^T).
RotationState composeRotations(const RotationState& A, const RotationState& B);

class MotionModel {
 public:
  MotionModel(std::function<RotationState(double)> rotation, std::function<TranslationState(double)> translation)
      : rotation_(std::move(rotation)), translation_(std::move(translation)) {}

  RotationState rotationAt(double s) const { return rotation_(s); }
  TranslationState translationAt(double s) const { return translation_(s); }

 private:
  std::function<RotationState(double)> rotation_;
  std::function<TranslationState(double)> translation_;
};

}  // namespace detail
}  // namespace simulation
}  // namespace obscal
