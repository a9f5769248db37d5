// Discrete process noise of the IMU error state from Kalibr-style noise parameters.
//
// Contract
//   The four densities carry the names and units of Kalibr's imu.yaml:
//     gyroscope_noise_density      sigma_g   rad/s/sqrt(Hz)      (white noise on u_omega)
//     accelerometer_noise_density  sigma_a   m/s^2/sqrt(Hz)      (white noise on u_acc)
//     gyroscope_random_walk        sigma_bg  rad/s^2/sqrt(Hz)    (b_gyro_dot = w_bg)
//     accelerometer_random_walk    sigma_ba  m/s^3/sqrt(Hz)      (b_accel_dot = w_ba)
//   Q_c = diag(sigma_g^2 I, sigma_a^2 I, sigma_bg^2 I, sigma_ba^2 I) is the power spectral density of
//   w = (w_g, w_a, w_bg, w_ba) (noise ordering of imu_state.h). For one interval [t_k, t_k + h]:
//     Q_d = int_0^h Phi(t_k + h, t_k + s) L_c(s) Q_c L_c(s)^T Phi(t_k + h, t_k + s)^T ds
//   by 4-point Gauss-Legendre quadrature, Phi and L_c on the exact nominal inside the interval.
//   So P_{k+1} = Phi_k P_k Phi_k^T + Q_d,k is the covariance of the error of the noisy propagation
//   (a discrete simulator draws per-sample white noise with std sigma/sqrt(h), bias steps sigma sqrt(h)).
//
// Errors: InvalidArgument if a density is negative or not finite, or the trajectory is malformed.
#pragma once

#include <vector>

#include "obscal/stm/imu_kinematics.h"
#include "obscal/stm/imu_state.h"

namespace obscal {

struct ImuNoiseParameters {
  double gyroscope_noise_density = 0.0;
  double accelerometer_noise_density = 0.0;
  double gyroscope_random_walk = 0.0;
  double accelerometer_random_walk = 0.0;

  // Throws InvalidArgument naming the field that is negative or not finite.
  void validate() const;
  // Q_c (12x12, diagonal).
  ImuNoiseMatrix continuousNoiseDensity() const;
};

// Q_d of one interval of length dt_s starting at state x with input u.
ImuErrorMatrix imuDiscreteProcessNoise(const ImuState& x, const ImuSample& u, double dt_s,
                                       const ImuNoiseParameters& noise,
                                       const Eigen::Vector3d& g_a = standardGravity());

// Q_d,k for every interval k = 0..N-1 of the trajectory.
std::vector<ImuErrorMatrix> imuDiscreteProcessNoise(const ImuNominalTrajectory& trajectory,
                                                    const ImuNoiseParameters& noise);

}  // namespace obscal
