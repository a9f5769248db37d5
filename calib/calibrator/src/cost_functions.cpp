#include "obscal/calib/cost_functions.h"

#include <Eigen/Cholesky>

#include "obscal/core/ceres_manifolds.h"
#include "obscal/core/errors.h"
#include "obscal/models/global_position.h"
#include "obscal/models/relative_pose.h"
#include "pose_block_jacobian.h"

namespace obscal {

using detail::writePoseJacobian;

Eigen::MatrixXd sqrtInformation(const Eigen::MatrixXd& covariance, const char* what) {
  validateCovariance(covariance, what);
  const Eigen::MatrixXd information = covariance.inverse();
  const Eigen::LLT<Eigen::MatrixXd> llt(0.5 * (information + information.transpose()));
  return llt.matrixU();  // U^T U = information
}

RelativePoseCost::RelativePoseCost(const SE3& T_ij_measured, const Matrix6d& covariance)
    : measured_(T_ij_measured), sqrt_information_(sqrtInformation(covariance, "odometry increment")) {}

namespace {

// The whitened odometry-increment residual of `measured` between the pose blocks parameters[0..1],
// and its Jacobians with respect to them; shared by both increment costs.
void evaluateIncrement(const SE3& measured, const Matrix6d& sqrt_information, const double* const* parameters,
                       double* residuals, double** jacobians) {
  RelativePoseJacobians J;
  const SE3 predicted =
      predictRelativePose(se3FromParameters(parameters[0]), se3FromParameters(parameters[1]), jacobians ? &J : nullptr);
  Matrix6d J_e_pred;
  Eigen::Map<Vector6d>{residuals} = sqrt_information * relativePoseError(measured, predicted, jacobians ? &J_e_pred : nullptr);
  if (jacobians) {
    const Matrix6d W = sqrt_information * J_e_pred;
    if (jacobians[0]) writePoseJacobian<6>(W * J.J_y_T_i, parameters[0], jacobians[0]);
    if (jacobians[1]) writePoseJacobian<6>(W * J.J_y_T_j, parameters[1], jacobians[1]);
  }
}

}  // namespace

bool RelativePoseCost::Evaluate(const double* const* parameters, double* residuals, double** jacobians) const {
  evaluateIncrement(measured_, sqrt_information_, parameters, residuals, jacobians);
  return true;
}

RelativePoseInFrameCost::RelativePoseInFrameCost(const SE3& T_ij_measured, const Matrix6d& covariance)
    : measured_(T_ij_measured), sqrt_information_(sqrtInformation(covariance, "odometry increment")) {}

bool RelativePoseInFrameCost::Evaluate(const double* const* parameters, double* residuals, double** jacobians) const {
  const Eigen::Map<const Eigen::Vector3d> eps(parameters[2]);
  const SE3 measured(measured_.rotation(), SO3::Exp(eps).act(measured_.translation()));
  evaluateIncrement(measured, sqrt_information_, parameters, residuals, jacobians);
  if (jacobians && jacobians[2]) {
    // e_r = Exp(eps) r_m - C_m C_p^T r_p; Exp(eps + d) = Exp(J_l(eps) d) Exp(eps) to first order.
    Eigen::Matrix<double, 6, 3> J_e_eps = Eigen::Matrix<double, 6, 3>::Zero();
    J_e_eps.bottomRows<3>() = -SO3::hat(measured.translation()) * SO3::leftJacobian(eps);
    Eigen::Map<Eigen::Matrix<double, 6, 3, Eigen::RowMajor>>{jacobians[2]} = sqrt_information_ * J_e_eps;
  }
  return true;
}

GlobalPoseCost::GlobalPoseCost(const SE3& T_ac_measured, const Matrix6d& covariance, const BodyTwist& twist_k,
                               Timestamp t_c_ns, Timestamp t_k_ns)
    : measured_(T_ac_measured),
      sqrt_information_(sqrtInformation(covariance, "global pose")),
      twist_(twist_k),
      stamp_gap_s_(toSeconds(t_c_ns - t_k_ns)) {}

bool GlobalPoseCost::Evaluate(const double* const* parameters, double* residuals, double** jacobians) const {
  const SE3 T_ab = se3FromParameters(parameters[0]);
  const SE3 T_bc = se3FromParameters(parameters[1]);
  const double dt = stamp_gap_s_ + parameters[2][0];
  GlobalPoseJacobians J;
  const SE3 predicted = predictGlobalPose(T_ab, twist_, dt, T_bc, jacobians ? &J : nullptr);
  Matrix6d J_e_pred;
  const Vector6d e = globalPoseError(measured_, predicted, jacobians ? &J_e_pred : nullptr);
  Eigen::Map<Vector6d>{residuals} = sqrt_information_ * e;
  if (jacobians) {
    const Matrix6d W = sqrt_information_ * J_e_pred;
    if (jacobians[0]) writePoseJacobian<6>(W * J.J_y_T_ab, parameters[0], jacobians[0]);
    if (jacobians[1]) writePoseJacobian<6>(W * J.J_y_T_bc, parameters[1], jacobians[1]);
    if (jacobians[2]) Eigen::Map<Vector6d>{jacobians[2]} = W * J.J_y_dt;
  }
  return true;
}

GlobalPositionCost::GlobalPositionCost(const Eigen::Vector3d& r_ca_a_measured, const Eigen::Matrix3d& covariance,
                                       const BodyTwist& twist_k, Timestamp t_c_ns, Timestamp t_k_ns)
    : measured_(r_ca_a_measured),
      sqrt_information_(sqrtInformation(covariance, "global position")),
      twist_(twist_k),
      stamp_gap_s_(toSeconds(t_c_ns - t_k_ns)) {}

bool GlobalPositionCost::Evaluate(const double* const* parameters, double* residuals, double** jacobians) const {
  const SE3 T_ab = se3FromParameters(parameters[0]);
  const Eigen::Map<const Eigen::Vector3d> r_cb_b(parameters[1]);
  const double dt = stamp_gap_s_ + parameters[2][0];
  GlobalPositionJacobians J;
  const Eigen::Vector3d predicted = predictGlobalPosition(T_ab, twist_, dt, r_cb_b, jacobians ? &J : nullptr);
  Eigen::Map<Eigen::Vector3d>{residuals} = sqrt_information_ * (measured_ - predicted);
  if (jacobians) {
    // e = y_meas - y_pred: de/dx = -dy/dx.
    if (jacobians[0]) {
      const Eigen::Matrix<double, 3, 6> J_e = -sqrt_information_ * J.J_y_T_ab;
      writePoseJacobian<3>(J_e, parameters[0], jacobians[0]);
    }
    if (jacobians[1]) {
      Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>{jacobians[1]} = -sqrt_information_ * J.J_y_r_cb_b;
    }
    if (jacobians[2]) Eigen::Map<Eigen::Vector3d>{jacobians[2]} = -sqrt_information_ * J.J_y_dt;
  }
  return true;
}

}  // namespace obscal
