#include "obscal/stm/imu_preintegration.h"

#include <cmath>
#include <sstream>
#include <string>

#include "obscal/core/errors.h"
#include "obscal/stm/imu_kinematics.h"
#include "obscal/stm/imu_process_noise.h"
#include "obscal/stm/imu_state_transition.h"

namespace obscal {
namespace {

void requireFinite(const Eigen::Vector3d& v, const char* what) {
  if (!v.allFinite()) {
    std::ostringstream msg;
    msg << "ImuPreintegration: " << what << " is not finite: (" << v.transpose() << ")";
    throw InvalidArgument(msg.str());
  }
}

}  // namespace

ImuPreintegration::ImuPreintegration(const Eigen::Vector3d& b_gyro_lin, const Eigen::Vector3d& b_accel_lin,
                                     const ImuNoiseDensities& noise)
    : b_gyro_lin_(b_gyro_lin), b_accel_lin_(b_accel_lin), noise_(noise) {
  requireFinite(b_gyro_lin, "linearisation gyro bias");
  requireFinite(b_accel_lin, "linearisation accelerometer bias");
  // The same fields, validated by the process-noise model (names the offending field).
  ImuNoiseParameters parameters;
  parameters.gyroscope_noise_density = noise.gyroscope_noise_density;
  parameters.gyroscope_random_walk = noise.gyroscope_random_walk;
  parameters.accelerometer_noise_density = noise.accelerometer_noise_density;
  parameters.accelerometer_random_walk = noise.accelerometer_random_walk;
  parameters.validate();
}

void ImuPreintegration::integrate(const ImuSample& u, double dt_s) {
  if (!std::isfinite(dt_s) || dt_s < 0.0) {
    throw InvalidArgument("ImuPreintegration::integrate: dt_s must be finite and >= 0, got " + std::to_string(dt_s));
  }
  requireFinite(u.gyro, "gyro sample");
  requireFinite(u.accel, "accelerometer sample");
  if (dt_s == 0.0) return;

  // The increment is the IMU state started at the identity with zero gravity (D77); its exact-step
  // Jacobians are those of imuIntervalTransition there (D79): rows (phi, v, p), columns
  //   state:  A = [[I, 0, 0], [0, I, 0], [0, h I, I]],   bias (b_g, b_a):  B = -d(step)/d(u_gyro, u_accel).
  ImuState x;
  x.X_ab = delta_;
  x.b_gyro = b_gyro_lin_;
  x.b_accel = b_accel_lin_;
  const Eigen::Vector3d zero_gravity = Eigen::Vector3d::Zero();
  const ImuErrorMatrix Phi = imuIntervalTransition(x, u, dt_s, zero_gravity);
  const Matrix9d A = Phi.topLeftCorner<9, 9>();
  const Matrix96d B = Phi.block<9, 6>(0, ImuIndex::kBiasGyro);

  // Discrete white noise held over the sample (D80): variance density^2 / dt_s per axis; the sign of
  // B (input versus bias) cancels in B Sigma B^T.
  Eigen::Matrix<double, 6, 1> sigma2;
  sigma2.head<3>().setConstant(noise_.gyroscope_noise_density * noise_.gyroscope_noise_density / dt_s);
  sigma2.tail<3>().setConstant(noise_.accelerometer_noise_density * noise_.accelerometer_noise_density / dt_s);
  covariance_ = A * covariance_ * A.transpose() + B * sigma2.asDiagonal() * B.transpose();
  covariance_ = 0.5 * (covariance_ + covariance_.transpose());

  // Bias Jacobian (D81): the bias columns of Phi(t_j, t_i) = Phi_k Phi(t_k, t_i).
  bias_jacobian_ = A * bias_jacobian_ + B;

  delta_ = propagateImuState(x, u, dt_s, zero_gravity).X_ab;
  duration_s_ += dt_s;
}

SE23 ImuPreintegration::correctedDelta(const Eigen::Vector3d& b_gyro, const Eigen::Vector3d& b_accel) const {
  requireFinite(b_gyro, "gyro bias");
  requireFinite(b_accel, "accelerometer bias");
  Eigen::Matrix<double, 6, 1> db;
  db << b_gyro - b_gyro_lin_, b_accel - b_accel_lin_;
  return delta_.plus(bias_jacobian_ * db);
}

ImuState ImuPreintegration::predict(const ImuState& x_i, const Eigen::Vector3d& g_a) const {
  requireFinite(g_a, "gravity");
  const SE23 D = correctedDelta(x_i.b_gyro, x_i.b_accel);
  const double T = duration_s_;
  const Eigen::Matrix3d& C_i = x_i.C_ab().matrix();
  ImuState x_j;
  x_j.X_ab = SE23(x_i.C_ab() * D.rotation(), x_i.v_ba_a() + g_a * T + C_i * D.velocity(),
                  x_i.r_ba_a() + x_i.v_ba_a() * T + 0.5 * T * T * g_a + C_i * D.position());
  x_j.b_gyro = x_i.b_gyro;
  x_j.b_accel = x_i.b_accel;
  return x_j;
}

}  // namespace obscal
