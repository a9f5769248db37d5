#include "obscal/models/relative_pose.h"

#include "obscal/core/errors.h"
#include "pose_covariance.h"

namespace obscal {

SE3 predictRelativePose(const SE3& T_ab_i, const SE3& T_ab_j, RelativePoseJacobians* J) {
  const SE3 T_i_inv = T_ab_i.inverse();
  if (J) {
    // Perturbing T_j: Exp(C_i^T dphi) and C_i^T (dr - r_i^x dphi), i.e. Ad(T_i^{-1}).
    // Perturbing T_i: the inverse turns the perturbation into its negative, -Ad(T_i^{-1}).
    J->J_y_T_j = T_i_inv.Adjoint();
    J->J_y_T_i = -J->J_y_T_j;
  }
  return T_i_inv * T_ab_j;
}

Vector6d relativePoseError(const SE3& measured, const SE3& predicted, Matrix6d* J_e_pred) {
  const Vector6d e = measured.minus(predicted);
  if (J_e_pred) {
    // e_phi = Log(Exp(e_phi) Exp(-d_phi)) ~ e_phi - J_r^-1(e_phi) d_phi;
    // e_r = r_m - C_m C_p^T Exp(-d_phi) (d_r + Exp(d_phi) r_p) ~ e_r - C_m C_p^T d_r.
    J_e_pred->setZero();
    J_e_pred->topLeftCorner<3, 3>() = -SO3::rightJacobianInverse(e.head<3>());
    J_e_pred->bottomRightCorner<3, 3>() = -(measured.rotation() * predicted.rotation().inverse()).matrix();
  }
  return e;
}

Matrix6d relativePoseCovariance(double sigma_rotation_rad, double sigma_position_m) {
  return detail::isotropicPoseCovariance(sigma_rotation_rad, sigma_position_m, "relativePoseCovariance");
}

Matrix6d relativePoseCovariance(const Matrix6d& covariance) {
  validateCovariance(covariance, "relativePoseCovariance");
  return covariance;
}

}  // namespace obscal
