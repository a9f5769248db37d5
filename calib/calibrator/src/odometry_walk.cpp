#include "odometry_walk.h"

namespace obscal::detail {

Matrix6d randomWalkCovariance(double q_rotation, double q_translation, double dt) {
  Eigen::Matrix<double, 6, 1> variances;
  variances << Eigen::Vector3d::Constant(q_rotation * q_rotation * dt + 1e-12),
      Eigen::Vector3d::Constant(q_translation * q_translation * dt + 1e-12);
  return variances.asDiagonal();
}

Matrix6d odometryWalkCovariance(const NoiseLevels& noise, const SE3& T_ab_i, double dt) {
  Matrix6d covariance =
      randomWalkCovariance(noise.local_rotation_rad_per_sqrt_s, noise.local_translation_m_per_sqrt_s, dt);
  if (!noise.world_drift_centre_a) return covariance;
  // The rotation walk's share of the translation: dphi x l, seen in the body frame at i, and of
  // the point's error d: dphi x d, of covariance q_r^2 dt (tr(S) I - S) (D117).
  const DriftCentre& centre = *noise.world_drift_centre_a;
  const Eigen::Matrix3d C = T_ab_i.rotation().matrix();
  const Eigen::Matrix3d L = SO3::hat(T_ab_i.translation() - centre.position);
  const double rotation_variance = noise.local_rotation_rad_per_sqrt_s * noise.local_rotation_rad_per_sqrt_s * dt;
  const Eigen::Matrix3d cross = rotation_variance * C.transpose() * L * C;
  covariance.block<3, 3>(0, 3) += cross;
  covariance.block<3, 3>(3, 0) += cross.transpose();
  const Eigen::Matrix3d point_error =
      centre.covariance.trace() * Eigen::Matrix3d::Identity() - centre.covariance;
  covariance.block<3, 3>(3, 3) += rotation_variance * C.transpose() * (L * L.transpose() + point_error) * C;
  return covariance;
}

}  // namespace obscal::detail
