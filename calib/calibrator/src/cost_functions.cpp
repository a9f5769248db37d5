#include "obscal/calib/cost_functions.h"

#include <Eigen/Cholesky>

#include "obscal/core/ceres_manifolds.h"
#include "obscal/core/errors.h"
#include "obscal/core/skew.h"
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

RelativePoseNuisanceCost::RelativePoseNuisanceCost(const SE3& T_ij_measured, const Matrix6d& covariance,
                                                   const Nuisances& nuisances)
    : measured_(T_ij_measured), sqrt_information_(sqrtInformation(covariance, "odometry increment")), nuisances_(nuisances) {
  set_num_residuals(6);
  *mutable_parameter_block_sizes() = {7, 7};
  if (nuisances_.frame) mutable_parameter_block_sizes()->push_back(3);
  if (nuisances_.scale) mutable_parameter_block_sizes()->push_back(2);
}

bool RelativePoseNuisanceCost::Evaluate(const double* const* parameters, double* residuals, double** jacobians) const {
  const int frame_block = nuisances_.frame ? 2 : -1;
  const int scale_block = nuisances_.scale ? (nuisances_.frame ? 3 : 2) : -1;
  const Eigen::Vector3d eps = nuisances_.frame ? Eigen::Vector3d(Eigen::Map<const Eigen::Vector3d>(parameters[frame_block]))
                                               : Eigen::Vector3d::Zero();
  const double scale = nuisances_.scale
                           ? 1.0 + parameters[scale_block][0] + parameters[scale_block][1] * nuisances_.scale_tau_min
                           : 1.0;
  const Eigen::Vector3d r_framed = SO3::Exp(eps).act(measured_.translation());  // Exp(eps) r_m
  const SE3 measured(measured_.rotation(), scale * r_framed);
  evaluateIncrement(measured, sqrt_information_, parameters, residuals, jacobians);
  if (!jacobians) return true;
  // Only the translation rows depend on the nuisances, each through r' = s Exp(eps) r_m (de_r/dr' = I).
  if (frame_block >= 0 && jacobians[frame_block]) {
    // Exp(eps + d) = Exp(J_l(eps) d) Exp(eps) to first order.
    Eigen::Matrix<double, 6, 3> J_e_eps = Eigen::Matrix<double, 6, 3>::Zero();
    J_e_eps.bottomRows<3>() = -scale * SO3::hat(r_framed) * SO3::leftJacobian(eps);
    Eigen::Map<Eigen::Matrix<double, 6, 3, Eigen::RowMajor>>{jacobians[frame_block]} = sqrt_information_ * J_e_eps;
  }
  if (scale_block >= 0 && jacobians[scale_block]) {
    Eigen::Matrix<double, 6, 2> J_e_scale = Eigen::Matrix<double, 6, 2>::Zero();
    J_e_scale.block<3, 1>(3, 0) = r_framed;
    J_e_scale.block<3, 1>(3, 1) = nuisances_.scale_tau_min * r_framed;
    Eigen::Map<Eigen::Matrix<double, 6, 2, Eigen::RowMajor>>{jacobians[scale_block]} = sqrt_information_ * J_e_scale;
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

GlobalPoseAtVelocityCost::GlobalPoseAtVelocityCost(const SE3& T_ac_measured, const Matrix6d& covariance,
                                                   const Eigen::Vector3d& omega_ba_b, Timestamp t_c_ns,
                                                   Timestamp t_k_ns)
    : measured_(T_ac_measured),
      sqrt_information_(sqrtInformation(covariance, "global pose")),
      omega_(omega_ba_b),
      stamp_gap_s_(toSeconds(t_c_ns - t_k_ns)) {}

namespace {

struct PoseAtVelocityJacobians {
  Matrix6d J_y_T_ab;
  Eigen::Matrix<double, 6, 3> J_y_v;
  Matrix6d J_y_T_bc;
  Vector6d J_y_dt;
};

// T_ac at body time t_k + dt of the keyframe (T_ab, v_ba_a) with rate omega: predictGlobalPose with
// the body-frame velocity C_ab^T v_ba_a, its Jacobians corrected for the velocity being a world-frame
// state (D109). Output perturbation: rotation left, position additive (globalPoseError's).
SE3 predictPoseAtVelocity(const SE3& T_ab, const Eigen::Vector3d& v_ba_a, const Eigen::Vector3d& omega, double dt,
                          const SE3& T_bc, PoseAtVelocityJacobians* J) {
  const BodyTwist twist{omega, T_ab.rotation().inverse().act(v_ba_a)};
  GlobalPoseJacobians G;
  const SE3 predicted = predictGlobalPose(T_ab, twist, dt, T_bc, J ? &G : nullptr);
  if (J) {
    J->J_y_T_ab = G.J_y_T_ab;
    J->J_y_T_ab.block<3, 3>(3, 0) += skew(v_ba_a * dt);  // (D109)
    J->J_y_v.setZero();
    J->J_y_v.bottomRows<3>() = dt * Eigen::Matrix3d::Identity();
    J->J_y_T_bc = G.J_y_T_bc;
    J->J_y_dt = G.J_y_dt;
  }
  return predicted;
}

}  // namespace

bool GlobalPoseAtVelocityCost::Evaluate(const double* const* parameters, double* residuals, double** jacobians) const {
  const Eigen::Map<const Eigen::Vector3d> v_ba_a(parameters[1]);
  PoseAtVelocityJacobians J;
  const SE3 predicted = predictPoseAtVelocity(se3FromParameters(parameters[0]), v_ba_a, omega_,
                                              stamp_gap_s_ + parameters[3][0], se3FromParameters(parameters[2]),
                                              jacobians ? &J : nullptr);
  Matrix6d J_e_pred;
  const Vector6d e = globalPoseError(measured_, predicted, jacobians ? &J_e_pred : nullptr);
  Eigen::Map<Vector6d>{residuals} = sqrt_information_ * e;
  if (jacobians) {
    const Matrix6d W = sqrt_information_ * J_e_pred;
    if (jacobians[0]) writePoseJacobian<6>(W * J.J_y_T_ab, parameters[0], jacobians[0]);
    if (jacobians[1]) Eigen::Map<Eigen::Matrix<double, 6, 3, Eigen::RowMajor>>{jacobians[1]} = W * J.J_y_v;
    if (jacobians[2]) writePoseJacobian<6>(W * J.J_y_T_bc, parameters[2], jacobians[2]);
    if (jacobians[3]) Eigen::Map<Vector6d>{jacobians[3]} = W * J.J_y_dt;
  }
  return true;
}

PoseAnchorCost::PoseAnchorCost(const SE3& anchor, double sigma_rotation_rad, double sigma_position_m) : anchor_(anchor) {
  inverse_sigma_ << Eigen::Vector3d::Constant(1.0 / sigma_rotation_rad), Eigen::Vector3d::Constant(1.0 / sigma_position_m);
}

bool PoseAnchorCost::Evaluate(const double* const* parameters, double* residuals, double** jacobians) const {
  const SE3 T = se3FromParameters(parameters[0]);
  Matrix6d J_e_pred;
  Eigen::Map<Vector6d>{residuals} = inverse_sigma_.asDiagonal() * globalPoseError(anchor_, T, jacobians ? &J_e_pred : nullptr);
  if (jacobians && jacobians[0]) {
    Matrix6d additive_from_split = Matrix6d::Identity();
    additive_from_split.block<3, 3>(3, 0) = -skew(T.translation());
    writePoseJacobian<6>(inverse_sigma_.asDiagonal() * J_e_pred * additive_from_split, parameters[0], jacobians[0]);
  }
  return true;
}

OdometryIncrementAtVelocityCost::OdometryIncrementAtVelocityCost(const SE3& T_ci_cj_measured,
                                                                 const Matrix6d& covariance, const End& i,
                                                                 const End& j)
    : measured_(T_ci_cj_measured),
      sqrt_information_(sqrtInformation(covariance, "odometry increment")),
      omega_i_(i.omega_ba_b),
      omega_j_(j.omega_ba_b),
      stamp_gap_i_s_(toSeconds(i.t_c_ns - i.t_k_ns)),
      stamp_gap_j_s_(toSeconds(j.t_c_ns - j.t_k_ns)) {}

bool OdometryIncrementAtVelocityCost::Evaluate(const double* const* parameters, double* residuals,
                                               double** jacobians) const {
  const SE3 T_bc = se3FromParameters(parameters[4]);
  const double tau = parameters[5][0];
  PoseAtVelocityJacobians Ji, Jj;
  const SE3 T_ac_i = predictPoseAtVelocity(se3FromParameters(parameters[0]), Eigen::Map<const Eigen::Vector3d>(parameters[1]),
                                           omega_i_, stamp_gap_i_s_ + tau, T_bc, jacobians ? &Ji : nullptr);
  const SE3 T_ac_j = predictPoseAtVelocity(se3FromParameters(parameters[2]), Eigen::Map<const Eigen::Vector3d>(parameters[3]),
                                           omega_j_, stamp_gap_j_s_ + tau, T_bc, jacobians ? &Jj : nullptr);
  RelativePoseJacobians R;
  const SE3 predicted = predictRelativePose(T_ac_i, T_ac_j, jacobians ? &R : nullptr);
  Matrix6d J_e_pred;
  Eigen::Map<Vector6d>{residuals} = sqrt_information_ * relativePoseError(measured_, predicted, jacobians ? &J_e_pred : nullptr);
  if (!jacobians) return true;
  // From the additive-position perturbation of T_ac_n to the split left one: dr_split = dr + r_n^x dphi.
  auto toSplit = [](const SE3& T) {
    Matrix6d M = Matrix6d::Identity();
    M.block<3, 3>(3, 0) = skew(T.translation());
    return M;
  };
  const Matrix6d W = sqrt_information_ * J_e_pred;
  const Matrix6d Wi = W * R.J_y_T_i * toSplit(T_ac_i);
  const Matrix6d Wj = W * R.J_y_T_j * toSplit(T_ac_j);
  if (jacobians[0]) writePoseJacobian<6>(Wi * Ji.J_y_T_ab, parameters[0], jacobians[0]);
  if (jacobians[1]) Eigen::Map<Eigen::Matrix<double, 6, 3, Eigen::RowMajor>>{jacobians[1]} = Wi * Ji.J_y_v;
  if (jacobians[2]) writePoseJacobian<6>(Wj * Jj.J_y_T_ab, parameters[2], jacobians[2]);
  if (jacobians[3]) Eigen::Map<Eigen::Matrix<double, 6, 3, Eigen::RowMajor>>{jacobians[3]} = Wj * Jj.J_y_v;
  if (jacobians[4]) writePoseJacobian<6>(Wi * Ji.J_y_T_bc + Wj * Jj.J_y_T_bc, parameters[4], jacobians[4]);
  if (jacobians[5]) Eigen::Map<Vector6d>{jacobians[5]} = Wi * Ji.J_y_dt + Wj * Jj.J_y_dt;
  return true;
}

GlobalPositionAtVelocityCost::GlobalPositionAtVelocityCost(const Eigen::Vector3d& r_ca_a_measured,
                                                           const Eigen::Matrix3d& covariance,
                                                           const Eigen::Vector3d& omega_ba_b, Timestamp t_c_ns,
                                                           Timestamp t_k_ns)
    : measured_(r_ca_a_measured),
      sqrt_information_(sqrtInformation(covariance, "global position")),
      omega_(omega_ba_b),
      stamp_gap_s_(toSeconds(t_c_ns - t_k_ns)) {}

bool GlobalPositionAtVelocityCost::Evaluate(const double* const* parameters, double* residuals,
                                            double** jacobians) const {
  const SE3 T_ab = se3FromParameters(parameters[0]);
  const Eigen::Map<const Eigen::Vector3d> v_ba_a(parameters[1]);
  const Eigen::Map<const Eigen::Vector3d> r_cb_b(parameters[2]);
  const double dt = stamp_gap_s_ + parameters[3][0];
  const BodyTwist twist{omega_, T_ab.rotation().inverse().act(v_ba_a)};
  GlobalPositionJacobians J;
  const Eigen::Vector3d predicted = predictGlobalPosition(T_ab, twist, dt, r_cb_b, jacobians ? &J : nullptr);
  Eigen::Map<Eigen::Vector3d>{residuals} = sqrt_information_ * (measured_ - predicted);
  if (jacobians) {
    // e = y_meas - y_pred: de/dx = -dy/dx.
    if (jacobians[0]) {
      Eigen::Matrix<double, 3, 6> J_y_T_ab = J.J_y_T_ab;
      J_y_T_ab.leftCols<3>() += skew(v_ba_a * dt);  // (D109)
      writePoseJacobian<3>(-sqrt_information_ * J_y_T_ab, parameters[0], jacobians[0]);
    }
    if (jacobians[1]) {
      Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>{jacobians[1]} = -sqrt_information_ * dt;
    }
    if (jacobians[2]) {
      Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>{jacobians[2]} = -sqrt_information_ * J.J_y_r_cb_b;
    }
    if (jacobians[3]) Eigen::Map<Eigen::Vector3d>{jacobians[3]} = -sqrt_information_ * J.J_y_dt;
  }
  return true;
}

}  // namespace obscal
