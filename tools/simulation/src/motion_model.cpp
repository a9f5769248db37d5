#include "motion_model.h"

namespace obscal {
namespace simulation {
namespace detail {

RotationState axisRotation(const Eigen::Vector3d& k, double theta, double theta_rate, double theta_accel) {
  return {SO3::Exp(theta * k), theta_rate * k, theta_accel * k};
}

RotationState composeRotations(const RotationState& A, const RotationState& B) {
  const Eigen::Matrix3d C_B_T = B.C_ab.matrix().transpose();
  const Eigen::Vector3d omega_A_in_B = C_B_T * A.omega_ba_b;
  return {A.C_ab * B.C_ab, omega_A_in_B + B.omega_ba_b,
          C_B_T * A.alpha_ba_b - B.omega_ba_b.cross(omega_A_in_B) + B.alpha_ba_b};
}

}  // namespace detail
}  // namespace simulation
}  // namespace obscal
