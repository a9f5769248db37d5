// Shared fixtures of the stm tests: one fixed, varied IMU input sequence and an independent
// integrator of the true nonlinear IMU kinematics.
//
// The motion: 200 Hz for 2 s, the body rate turning about an axis that changes with time (each
// component a different sinusoid) and a specific force that varies in magnitude and direction,
// from a pose far from the origin (|r| ~ 4 m, |v| ~ 1 m/s) so that the r^x C and v^x C blocks of
// the error dynamics are large, with non-zero nominal biases.
//
// withWhiteImuNoise adds the discretised white reading noise the simulator draws (per sample, standard
// deviation density / sqrt(dt) per axis, held over the sample); preintegrateSamples runs an
// ImuPreintegration over every interval of a sample list.
//
// trueImuKinematics integrates C_dot = C omega^x, v_dot = C a + g, r_dot = v, b_dot = w_b with
// classic RK4 on the 3x3 matrix C (re-orthonormalised at the end of each sample interval), i.e.
// without the Gamma closed forms of the library, so that it can check them.
#pragma once

#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "obscal/core/so3.h"
#include "obscal/core/skew.h"
#include "obscal/stm/imu_kinematics.h"
#include "obscal/stm/imu_preintegration.h"
#include "obscal/stm/imu_state.h"

namespace obscal::test {

inline std::vector<StampedImuSample> variedImuSamples(double duration_s = 2.0, double rate_hz = 200.0) {
  std::vector<StampedImuSample> samples;
  const int n = static_cast<int>(std::lround(duration_s * rate_hz));
  for (int k = 0; k <= n; ++k) {
    const double t = k / rate_hz;
    StampedImuSample s;
    s.t_ns = fromSeconds(10.0 + t);  // a non-zero epoch
    s.sample.gyro = Eigen::Vector3d(0.8 * std::sin(1.3 * t), 0.6 * std::cos(0.7 * t) + 0.3, 0.9 * std::sin(2.1 * t + 0.5));
    s.sample.accel = Eigen::Vector3d(1.5 * std::sin(0.9 * t), 2.0 * std::cos(1.7 * t), 9.8 + 1.2 * std::sin(1.1 * t));
    samples.push_back(s);
  }
  return samples;
}

inline ImuState variedImuInitialState() {
  ImuState x;
  x.X_ab = SE23(SO3::Exp(Eigen::Vector3d(0.3, -0.2, 0.5)), Eigen::Vector3d(1.0, 0.5, -0.2),
                Eigen::Vector3d(3.0, -2.0, 1.0));
  x.b_gyro = Eigen::Vector3d(0.01, -0.02, 0.015);
  x.b_accel = Eigen::Vector3d(0.1, -0.05, 0.08);
  return x;
}

// The samples with white reading noise at the given densities (the last sample only marks the end).
inline std::vector<StampedImuSample> withWhiteImuNoise(std::vector<StampedImuSample> samples,
                                                       const ImuNoiseDensities& noise, std::mt19937& rng) {
  std::normal_distribution<double> unit(0.0, 1.0);
  for (std::size_t k = 0; k + 1 < samples.size(); ++k) {
    const double dt = toSeconds(samples[k + 1].t_ns - samples[k].t_ns);
    for (int a = 0; a < 3; ++a) {
      samples[k].sample.gyro(a) += noise.gyroscope_noise_density / std::sqrt(dt) * unit(rng);
      samples[k].sample.accel(a) += noise.accelerometer_noise_density / std::sqrt(dt) * unit(rng);
    }
  }
  return samples;
}

inline ImuPreintegration preintegrateSamples(const std::vector<StampedImuSample>& samples,
                                             const Eigen::Vector3d& b_gyro, const Eigen::Vector3d& b_accel,
                                             const ImuNoiseDensities& noise) {
  ImuPreintegration pre(b_gyro, b_accel, noise);
  for (std::size_t k = 0; k + 1 < samples.size(); ++k) {
    pre.integrate(samples[k].sample, toSeconds(samples[k + 1].t_ns - samples[k].t_ns));
  }
  return pre;
}

// The true IMU state derivative with noise w = (w_g, w_a, w_bg, w_ba) (docs/derivations.md (D14)).
struct ImuDerivative {
  Eigen::Matrix3d C_dot;
  Eigen::Vector3d v_dot, r_dot, bg_dot, ba_dot;
};

struct RawImuState {
  Eigen::Matrix3d C;
  Eigen::Vector3d v, r, bg, ba;
};

inline ImuDerivative imuDerivative(const RawImuState& x, const ImuSample& u, const ImuNoiseVector& w,
                                   const Eigen::Vector3d& g) {
  const Eigen::Vector3d omega = u.gyro - x.bg - w.segment<3>(0);
  const Eigen::Vector3d a = u.accel - x.ba - w.segment<3>(3);
  return {x.C * skew(omega), x.C * a + g, x.v, w.segment<3>(6), w.segment<3>(9)};
}

inline RawImuState axpy(const RawImuState& x, double h, const ImuDerivative& d) {
  return {x.C + h * d.C_dot, x.v + h * d.v_dot, x.r + h * d.r_dot, x.bg + h * d.bg_dot, x.ba + h * d.ba_dot};
}

// One RK4 step of length h (may be negative) with constant input and noise.
inline RawImuState rk4Step(const RawImuState& x, const ImuSample& u, const ImuNoiseVector& w, const Eigen::Vector3d& g,
                           double h) {
  const ImuDerivative k1 = imuDerivative(x, u, w, g);
  const ImuDerivative k2 = imuDerivative(axpy(x, 0.5 * h, k1), u, w, g);
  const ImuDerivative k3 = imuDerivative(axpy(x, 0.5 * h, k2), u, w, g);
  const ImuDerivative k4 = imuDerivative(axpy(x, h, k3), u, w, g);
  RawImuState out = x;
  out.C += h / 6.0 * (k1.C_dot + 2.0 * k2.C_dot + 2.0 * k3.C_dot + k4.C_dot);
  out.v += h / 6.0 * (k1.v_dot + 2.0 * k2.v_dot + 2.0 * k3.v_dot + k4.v_dot);
  out.r += h / 6.0 * (k1.r_dot + 2.0 * k2.r_dot + 2.0 * k3.r_dot + k4.r_dot);
  out.bg += h / 6.0 * (k1.bg_dot + 2.0 * k2.bg_dot + 2.0 * k3.bg_dot + k4.bg_dot);
  out.ba += h / 6.0 * (k1.ba_dot + 2.0 * k2.ba_dot + 2.0 * k3.ba_dot + k4.ba_dot);
  return out;
}

inline RawImuState toRaw(const ImuState& x) {
  return {x.C_ab().matrix(), x.v_ba_a(), x.r_ba_a(), x.b_gyro, x.b_accel};
}

inline ImuState fromRaw(const RawImuState& x) {
  ImuState out;
  out.X_ab = SE23(SO3::fromMatrix(x.C), x.v, x.r);
  out.b_gyro = x.bg;
  out.b_accel = x.ba;
  return out;
}

// The true kinematics over all sample intervals (ZOH inputs, no noise), `substeps` RK4 steps each.
inline std::vector<ImuState> trueImuKinematics(const ImuState& x0, const std::vector<StampedImuSample>& samples,
                                               const Eigen::Vector3d& g, int substeps) {
  std::vector<ImuState> states{x0};
  RawImuState x = toRaw(x0);
  for (std::size_t k = 0; k + 1 < samples.size(); ++k) {
    const double h = toSeconds(samples[k + 1].t_ns - samples[k].t_ns) / substeps;
    for (int j = 0; j < substeps; ++j) x = rk4Step(x, samples[k].sample, ImuNoiseVector::Zero(), g, h);
    states.push_back(fromRaw(x));
    x = toRaw(states.back());
  }
  return states;
}

}  // namespace obscal::test
