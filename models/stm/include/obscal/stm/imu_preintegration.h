// IMU preintegration between two keyframes on SE2(3), with its covariance and bias Jacobian
// (docs/derivations.md (D77)-(D81)).
//
// Contract
//   The increment DX_ij = (DC, Dv, Dp) of the samples between keyframes i and j, integrated at the
//   linearisation biases (b_g, b_a) given at construction, is the IMU propagation of the SAME exact
//   zero-order-hold step as imu_kinematics.h started at the identity with zero gravity (D77):
//     DC' = DC Exp(omega h),  Dv' = Dv + DC h Gamma1(omega h) a,  Dp' = Dp + Dv h + DC h^2 Gamma2(omega h) a,
//     omega = u_gyro - b_g, a = u_accel - b_a.
//   In terms of the keyframe states (D78), with T = duration_s():
//     DC = C_i^T C_j,  Dv = C_i^T (v_j - v_i - g T),  Dp = C_i^T (r_j - r_i - v_i T - g T^2 / 2),
//   so predict(x_i, g) with x_i's biases equal to the linearisation biases reproduces propagateImu over
//   the same samples to round-off.
//   Perturbation of the increment: the project's split LEFT perturbation on SE2(3) (SE23::plus),
//     DX = DXbar [+] (dphi, dv, dp):  DC = Exp(dphi) DCbar, Dv = dv + Exp(dphi) Dvbar, Dp = dp + Exp(dphi) Dpbar.
//   covariance() is that of the error DX_measured [-] DX_true caused by white sensor noise, discretised
//   as the simulator does (tools/simulation sensor_streams.h): per sample, noise of variance
//   density^2 / dt_s held over the sample (D80). The bias random walk inside the interval is NOT in it:
//   the biases are constant between keyframes in this model, and their walk is the separate residual
//   b_j - b_i of ImuPreintegrationCost (D83).
//   biasJacobian() J = d(DX(b) [-] DX(bbar)) / d(b_g, b_a) at the linearisation biases (D81); the
//   first-order correction to biases b is DX(b) ~ DXbar [+] J (b - bbar). Its error is second order in
//   the gyro bias (1.2 % of the correction for 0.02 rad/s over 1 s of the test motion) and zero in
//   the accelerometer bias: a caller whose bias estimate moves far re-integrates at the new biases.
//   Per-sample Jacobians are those of the exact step (imuIntervalTransition with zero gravity, D79).
//
// Identities the tests check: noise-free predict == propagateImu (1e-9); covariance against a Monte
//   Carlo of noisy integrations (NEES in its chi-square band); biasJacobian against re-integration at
//   perturbed biases (the first-order error quarters when the perturbation halves).
//
// Errors: InvalidArgument naming the value for a non-finite linearisation bias, a negative or
//   non-finite noise density, a negative or non-finite dt_s, or a non-finite sample.
//
// Memory layout: value type; the increment is an SE23 (SO3 then two Eigen::Vector3d), the covariance and
//   bias Jacobian fixed-size Eigen matrices (column-major).
#pragma once

#include <Eigen/Core>

#include "obscal/core/se23.h"
#include "obscal/core/so3.h"
#include "obscal/stm/imu_state.h"

namespace obscal {

// Kalibr imu.yaml parameters, continuous time.
struct ImuNoiseDensities {
  double gyroscope_noise_density = 0.0;      // rad/s/sqrt(Hz)
  double gyroscope_random_walk = 0.0;        // rad/s^2/sqrt(Hz)
  double accelerometer_noise_density = 0.0;  // m/s^2/sqrt(Hz)
  double accelerometer_random_walk = 0.0;    // m/s^3/sqrt(Hz)
};

using Matrix9d = Eigen::Matrix<double, 9, 9>;
using Matrix96d = Eigen::Matrix<double, 9, 6>;

// Preintegrated IMU increment between keyframes i and j, linearised at biases (b_g, b_a).
class ImuPreintegration {
 public:
  // Rows and columns of covariance() and rows of biasJacobian(): (dphi, dv, dp).
  static constexpr int kPhi = 0;
  static constexpr int kVelocity = 3;
  static constexpr int kPosition = 6;
  // Columns of biasJacobian(): (b_gyro, b_accel).
  static constexpr int kBiasGyro = 0;
  static constexpr int kBiasAccel = 3;

  ImuPreintegration(const Eigen::Vector3d& b_gyro_lin, const Eigen::Vector3d& b_accel_lin,
                    const ImuNoiseDensities& noise);

  // Adds one sample u held over dt_s (ZOH), dt_s >= 0 (dt_s = 0 changes nothing).
  void integrate(const ImuSample& u, double dt_s);

  double duration_s() const { return duration_s_; }
  const SO3& deltaRotation() const { return delta_.rotation(); }           // Delta C_ij
  const Eigen::Vector3d& deltaVelocity() const { return delta_.velocity(); }
  const Eigen::Vector3d& deltaPosition() const { return delta_.position(); }
  // The increment as one SE2(3) element (DC, Dv, Dp), the object the perturbation above acts on.
  const SE23& delta() const { return delta_; }
  const Matrix9d& covariance() const { return covariance_; }     // of the residual order (dphi, dv, dp)
  const Matrix96d& biasJacobian() const { return bias_jacobian_; }  // d(dphi, dv, dp) / d(b_gyro, b_accel)
  const Eigen::Vector3d& gyroBiasLin() const { return b_gyro_lin_; }
  const Eigen::Vector3d& accelBiasLin() const { return b_accel_lin_; }
  const ImuNoiseDensities& noise() const { return noise_; }

  // The increment corrected to first order for biases (b_gyro, b_accel): DXbar [+] J (b - bbar) (D81).
  SE23 correctedDelta(const Eigen::Vector3d& b_gyro, const Eigen::Vector3d& b_accel) const;

  // The state at j predicted from x_i (biases of x_i, first-order bias correction) and gravity g_a (D78):
  //   C_j = C_i DC,  v_j = v_i + g T + C_i Dv,  r_j = r_i + v_i T + g T^2 / 2 + C_i Dp,  biases of x_i.
  ImuState predict(const ImuState& x_i, const Eigen::Vector3d& g_a) const;

 private:
  Eigen::Vector3d b_gyro_lin_;
  Eigen::Vector3d b_accel_lin_;
  ImuNoiseDensities noise_;
  double duration_s_ = 0.0;
  SE23 delta_;
  Matrix9d covariance_ = Matrix9d::Zero();
  Matrix96d bias_jacobian_ = Matrix96d::Zero();
};

}  // namespace obscal
