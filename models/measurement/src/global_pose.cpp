#include "obscal/models/global_pose.h"

#include <algorithm>
#include <sstream>
#include <string>

#include <Eigen/Cholesky>

#include "obscal/core/errors.h"
#include "obscal/core/skew.h"
#include "pose_covariance.h"
#include "time_shift.h"

namespace obscal {

SE3 predictGlobalPose(const SE3& T_ab, const BodyTwist& twist, double dt_s, const SE3& T_bc,
                      GlobalPoseJacobians* J) {
  const detail::ShiftedPose s = detail::shiftPose(T_ab, twist, dt_s);
  const Eigen::Matrix3d& C_s = s.C_ab.matrix();
  const Eigen::Vector3d& r_cb_b = T_bc.translation();
  const Eigen::Vector3d y2 = s.r_ba_a + C_s * r_cb_b;
  if (J) {
    // docs/derivations.md (D24), with the shifted pose; J_y_dt for tau_bc (the source's tau_cb has the opposite sign).
    J->J_y_T_ab.setIdentity();
    J->J_y_T_ab.bottomLeftCorner<3, 3>() = -skew(y2);
    J->J_y_T_bc.setZero();
    J->J_y_T_bc.topLeftCorner<3, 3>() = C_s;
    J->J_y_T_bc.bottomLeftCorner<3, 3>() = -C_s * skew(r_cb_b);
    J->J_y_T_bc.bottomRightCorner<3, 3>() = C_s;
    J->J_y_dt.head<3>() = C_s * twist.omega_ba_b;
    J->J_y_dt.tail<3>() = detail::shiftedLeverArmRate(T_ab, twist, C_s, r_cb_b);
  }
  return SE3(s.C_ab * T_bc.rotation(), y2);
}

Vector6d globalPoseError(const SE3& measured, const SE3& predicted, Matrix6d* J_e_pred) {
  Vector6d e;
  e.head<3>() = (measured.rotation() * predicted.rotation().inverse()).Log();
  e.tail<3>() = measured.translation() - predicted.translation();
  if (J_e_pred) {
    // Log(Exp(e) Exp(-d)) = e - J_r^-1(e) d + O(d^2).
    J_e_pred->setZero();
    J_e_pred->topLeftCorner<3, 3>() = -SO3::rightJacobianInverse(e.head<3>());
    J_e_pred->bottomRightCorner<3, 3>() = -Eigen::Matrix3d::Identity();
  }
  return e;
}

void validateCovariance(const Eigen::MatrixXd& covariance, const char* what) {
  if (covariance.rows() != covariance.cols() || covariance.size() == 0) {
    throw InvalidArgument(std::string(what) + ": covariance must be a non-empty square matrix");
  }
  if (!covariance.allFinite()) throw InvalidArgument(std::string(what) + ": covariance has a non-finite entry");
  const double scale = std::max(1e-300, covariance.cwiseAbs().maxCoeff());
  if ((covariance - covariance.transpose()).cwiseAbs().maxCoeff() > 1e-9 * scale) {
    throw InvalidArgument(std::string(what) + ": covariance is not symmetric");
  }
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(covariance);
  if (ldlt.info() != Eigen::Success || !ldlt.isPositive() || (ldlt.vectorD().array() <= 0.0).any()) {
    throw InvalidArgument(std::string(what) + ": covariance is not positive definite");
  }
}

Matrix6d globalPoseCovariance(double sigma_rotation_rad, double sigma_position_m) {
  return detail::isotropicPoseCovariance(sigma_rotation_rad, sigma_position_m, "globalPoseCovariance");
}

}  // namespace obscal
