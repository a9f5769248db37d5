// Ceres cost functions of the calibrator, with analytic Jacobians (docs/derivations.md (D31)-(D35), ambient
// Jacobian (D11)).
//
// Parameter blocks (memory layout as core/ceres_manifolds.h):
//   body pose T_ab_k and extrinsic T_bc: 7 doubles (q_xyzw, r), manifold Se3Manifold;
//   lever arm r_cb_b: 3 doubles (Euclidean); time offset tau_bc: 1 double (seconds).
// Each cost computes its Jacobian with respect to the project's tangent perturbations (from the
// measurement models) and hands Ceres the ambient Jacobian J_tangent * MinusJacobian(x), which
// Ceres multiplies by PlusJacobian(x); MinusJacobian * PlusJacobian = I makes the product exactly
// J_tangent. test/calib/cost_functions_test.cpp checks every cost against central differences.
// Residuals are whitened: r = L^T e with L L^T = R^-1 (R the measurement covariance).
#pragma once

#include <ceres/cost_function.h>
#include <ceres/sized_cost_function.h>

#include <Eigen/Core>

#include "obscal/core/se3.h"
#include "obscal/core/time.h"
#include "obscal/core/body_twist.h"
#include "obscal/models/global_pose.h"

namespace obscal {

// Upper-triangular square root W of an information matrix, W^T W = covariance^-1. Throws
// InvalidArgument (naming `what`) unless the covariance is symmetric positive definite.
Eigen::MatrixXd sqrtInformation(const Eigen::MatrixXd& covariance, const char* what);

// Odometry increment between two keyframes: e = y_meas [-] (T_i^-1 T_j) in the split SE(3)
// perturbation. Blocks: T_ab_i (7), T_ab_j (7).
class RelativePoseCost final : public ceres::SizedCostFunction<6, 7, 7> {
 public:
  RelativePoseCost(const SE3& T_ij_measured, const Matrix6d& covariance);
  bool Evaluate(const double* const* parameters, double* residuals, double** jacobians) const override;

 private:
  SE3 measured_;
  Matrix6d sqrt_information_;
};

// Odometry increment with nuisances of the odometry itself, each optional:
//   - a translation frame turned by a constant, unknown rotation eps against the odometry's
//     attitude (a VIO whose positions and attitude disagree, a wheel-odometry frame not aligned
//     with the body);
//   - a scale s = 1 + a + b tau of its translation (a wheel radius off by a percent, the scale
//     drift of monocular VO or SLAM), tau the increment's mid time in minutes since the scale's
//     origin (docs/derivations.md (D33)).
// y' = (C_m, s Exp(eps) r_m), e = y' [-] (T_i^-1 T_j). The rotation part is that of
// RelativePoseCost; with e_r = r' - C_m C_p^T r_p (D26):
//   de_r/deps = -s (Exp(eps) r_m)^x J_l(eps),  de_r/da = Exp(eps) r_m,  de_r/db = tau Exp(eps) r_m.
// Blocks: T_ab_i (7), T_ab_j (7), then eps (3, Euclidean, rad) if the frame is free, then (a, b)
// (2, Euclidean; b per minute) if the scale is.
class RelativePoseNuisanceCost final : public ceres::CostFunction {
 public:
  struct Nuisances {
    bool frame = false;
    bool scale = false;
    double scale_tau_min = 0.0;  // tau of this increment
  };
  RelativePoseNuisanceCost(const SE3& T_ij_measured, const Matrix6d& covariance, const Nuisances& nuisances);
  bool Evaluate(const double* const* parameters, double* residuals, double** jacobians) const override;

 private:
  SE3 measured_;
  Matrix6d sqrt_information_;
  Nuisances nuisances_;
};

// Global pose at stamp t_c against keyframe k (body time t_k): e = globalPoseError(y_meas,
// predictGlobalPose(T_ab_k, twist_k, dt, T_bc)) with dt = (t_c - t_k) + tau_bc.
// Blocks: T_ab_k (7), T_bc (7), tau_bc (1).
class GlobalPoseCost final : public ceres::SizedCostFunction<6, 7, 7, 1> {
 public:
  GlobalPoseCost(const SE3& T_ac_measured, const Matrix6d& covariance, const BodyTwist& twist_k, Timestamp t_c_ns,
                 Timestamp t_k_ns);
  bool Evaluate(const double* const* parameters, double* residuals, double** jacobians) const override;

 private:
  SE3 measured_;
  Matrix6d sqrt_information_;
  BodyTwist twist_;
  double stamp_gap_s_;  // t_c - t_k
};

// Global position at stamp t_c: e = r_meas - predictGlobalPosition(T_ab_k, twist_k, dt, r_cb_b).
// Blocks: T_ab_k (7), r_cb_b (3), tau_bc (1).
class GlobalPositionCost final : public ceres::SizedCostFunction<3, 7, 3, 1> {
 public:
  GlobalPositionCost(const Eigen::Vector3d& r_ca_a_measured, const Eigen::Matrix3d& covariance,
                     const BodyTwist& twist_k, Timestamp t_c_ns, Timestamp t_k_ns);
  bool Evaluate(const double* const* parameters, double* residuals, double** jacobians) const override;

 private:
  Eigen::Vector3d measured_;
  Eigen::Matrix3d sqrt_information_;
  BodyTwist twist_;
  double stamp_gap_s_;
};

// The IMU body's keyframes carry their velocity v_ba_a as a state: the global measurement against
// keyframe k then shifts the body pose by r_ba_a + v_ba_a dt (world frame) and C_ab Exp(omega dt),
// omega the keyframe's rate (gyro less bias, given). The prediction equals predictGlobalPose /
// predictGlobalPosition with v_ba_b = C_ab^T v_ba_a, but the shift does not turn with the keyframe's
// attitude: the body-frame twist of GlobalPoseCost, frozen at the attitude of its creation, would
// turn it, and so read information about the attitude (and through it the extrinsic rotation) out
// of the time shift that the data do not hold (docs/derivations.md (D109)). Jacobians: those of the
// models with the attitude column of the position rows corrected by (v_ba_a dt)^x, and
// d y_r / d v_ba_a = dt I.
// Blocks: T_ab_k (7), v_ba_a_k (3), then T_bc (7) or r_cb_b (3), then tau_bc (1).
class GlobalPoseAtVelocityCost final : public ceres::SizedCostFunction<6, 7, 3, 7, 1> {
 public:
  GlobalPoseAtVelocityCost(const SE3& T_ac_measured, const Matrix6d& covariance, const Eigen::Vector3d& omega_ba_b,
                           Timestamp t_c_ns, Timestamp t_k_ns);
  bool Evaluate(const double* const* parameters, double* residuals, double** jacobians) const override;

 private:
  SE3 measured_;
  Matrix6d sqrt_information_;
  Eigen::Vector3d omega_;
  double stamp_gap_s_;
};

class GlobalPositionAtVelocityCost final : public ceres::SizedCostFunction<3, 7, 3, 3, 1> {
 public:
  GlobalPositionAtVelocityCost(const Eigen::Vector3d& r_ca_a_measured, const Eigen::Matrix3d& covariance,
                               const Eigen::Vector3d& omega_ba_b, Timestamp t_c_ns, Timestamp t_k_ns);
  bool Evaluate(const double* const* parameters, double* residuals, double** jacobians) const override;

 private:
  Eigen::Vector3d measured_;
  Eigen::Matrix3d sqrt_information_;
  Eigen::Vector3d omega_;
  double stamp_gap_s_;
};

// A prior that anchors one pose: e = globalPoseError(anchor, T_ab), whitened by sigma_rotation_rad and
// sigma_position_m. It fixes the gauge of a window whose factors see only increments (the world of
// an odometry sensor's increments against an IMU is free in yaw and position, and in tilt with the
// gravity estimate), so it adds no information on anything the data determine.
// Block: T_ab (7). Jacobian: J_e_pred [[I, 0], [-r^x, I]] (the split left perturbation of the block
// as the additive-position perturbation of the error's prediction).
class PoseAnchorCost final : public ceres::SizedCostFunction<6, 7> {
 public:
  PoseAnchorCost(const SE3& anchor, double sigma_rotation_rad, double sigma_position_m);
  bool Evaluate(const double* const* parameters, double* residuals, double** jacobians) const override;

 private:
  SE3 anchor_;
  Vector6d inverse_sigma_;
};

// An odometry sensor's increment against an IMU body (CalibratorOptions::PoseResiduals::kIncrements,
// IMU configuration F): the measured T_ci_cj = T_oc_i^-1 T_oc_j between the sensor's poses stamped
// t_c_i and t_c_j, against the prediction T_ac_i^-1 T_ac_j, where T_ac_n is the pose of
// GlobalPoseAtVelocityCost for keyframe n (time-shifted by its velocity and rate to t_c_n + tau).
// The sensor's world o never enters: only its increments do (docs/derivations.md (D113)).
// Error: relativePoseError (models/relative_pose.h), whitened by the increment's covariance.
// Jacobians: the chain J_e_pred J_y_T_n M_n J_Tac_n, with J_Tac_n those of the pose at velocity and
// M_n = [[I, 0], [r_n^x, I]] turning its perturbation (rotation left, position additive) into the
// split left one of the increment (r_n the predicted position of c at t_c_n).
// Blocks: T_ab_i (7), v_ba_a_i (3), T_ab_j (7), v_ba_a_j (3), T_bc (7), tau_bc (1).
class OdometryIncrementAtVelocityCost final : public ceres::SizedCostFunction<6, 7, 3, 7, 3, 7, 1> {
 public:
  struct End {
    Eigen::Vector3d omega_ba_b;  // the keyframe's rate (gyro less bias)
    Timestamp t_c_ns = 0;        // the sensor pose's stamp
    Timestamp t_k_ns = 0;        // the keyframe's body time
  };
  OdometryIncrementAtVelocityCost(const SE3& T_ci_cj_measured, const Matrix6d& covariance, const End& i, const End& j);
  bool Evaluate(const double* const* parameters, double* residuals, double** jacobians) const override;

 private:
  SE3 measured_;
  Matrix6d sqrt_information_;
  Eigen::Vector3d omega_i_, omega_j_;
  double stamp_gap_i_s_, stamp_gap_j_s_;  // t_c - t_k at each end
};

}  // namespace obscal
