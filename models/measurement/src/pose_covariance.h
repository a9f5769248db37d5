// The diagonal 6x6 covariance (rotation, position) of isotropic standard deviations, shared by the
// pose models; throws InvalidArgument naming `what` unless both are positive and finite.
#pragma once

#include <cmath>
#include <sstream>
#include <string>

#include "obscal/core/errors.h"
#include "obscal/models/global_pose.h"

namespace obscal::detail {

inline Matrix6d isotropicPoseCovariance(double sigma_rotation_rad, double sigma_position_m, const char* what) {
  if (!(sigma_rotation_rad > 0.0) || !(sigma_position_m > 0.0) || !std::isfinite(sigma_rotation_rad) ||
      !std::isfinite(sigma_position_m)) {
    std::ostringstream msg;
    msg << what << ": standard deviations must be positive and finite (rotation " << sigma_rotation_rad
        << " rad, position " << sigma_position_m << " m)";
    throw InvalidArgument(msg.str());
  }
  Vector6d variances;
  variances << Eigen::Vector3d::Constant(sigma_rotation_rad * sigma_rotation_rad),
      Eigen::Vector3d::Constant(sigma_position_m * sigma_position_m);
  return variances.asDiagonal();
}

}  // namespace obscal::detail
