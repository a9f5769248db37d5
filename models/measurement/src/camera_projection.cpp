#include "obscal/models/camera_projection.h"

#include <cmath>
#include <sstream>

#include "obscal/core/errors.h"

namespace obscal {
namespace {

// docs/derivations.md (D28): D y/D X = dy/dp Dp/DX, block by block.
void chain(const Eigen::Matrix<double, 2, 3>& J_y_p, const LandmarkInCameraJacobians& J_p, CameraJacobians* J) {
  J->J_y_T_ab = J_y_p * J_p.J_p_T_ab;
  J->J_y_l_a = J_y_p * J_p.J_p_l_a;
  J->J_y_T_bc = J_y_p * J_p.J_p_T_bc;
  J->J_y_dt = J_y_p * J_p.J_p_dt;
}

}  // namespace

std::optional<Eigen::Vector2d> predictNormalizedProjection(const SE3& T_ab, const BodyTwist& twist, double dt_s,
                                                           const SE3& T_bc, const Eigen::Vector3d& l_a,
                                                           CameraJacobians* J) {
  LandmarkInCameraJacobians J_p;
  const Eigen::Vector3d p_c = landmarkInCamera(T_ab, twist, dt_s, T_bc, l_a, J ? &J_p : nullptr);
  Eigen::Matrix<double, 2, 3> J_y_p;
  const std::optional<Eigen::Vector2d> y = projectNormalized(p_c, J ? &J_y_p : nullptr);
  if (y && J) chain(J_y_p, J_p, J);
  return y;
}

std::optional<Eigen::Vector2d> predictPixel(const PinholeCamera& camera, const CameraAtShiftedPose& pose,
                                            const Eigen::Vector3d& l_a, CameraJacobians* J) {
  LandmarkInCameraJacobians J_p;
  const Eigen::Vector3d p_c = pose.landmarkInCamera(l_a, J ? &J_p : nullptr);
  Eigen::Matrix<double, 2, 3> J_y_p;
  const std::optional<Eigen::Vector2d> y = camera.project(p_c, J ? &J_y_p : nullptr);
  if (y && J) chain(J_y_p, J_p, J);
  return y;
}

std::optional<Eigen::Vector2d> predictPixel(const PinholeCamera& camera, const SE3& T_ab, const BodyTwist& twist,
                                            double dt_s, const SE3& T_bc, const Eigen::Vector3d& l_a,
                                            CameraJacobians* J) {
  return predictPixel(camera, CameraAtShiftedPose(T_ab, twist, dt_s, T_bc), l_a, J);
}

Eigen::Matrix2d imageNoiseCovariance(double sigma) {
  if (!(sigma > 0.0) || !std::isfinite(sigma)) {
    std::ostringstream msg;
    msg << "imageNoiseCovariance: sigma must be positive and finite (got " << sigma << ")";
    throw InvalidArgument(msg.str());
  }
  return Eigen::Matrix2d::Identity() * (sigma * sigma);
}

}  // namespace obscal
