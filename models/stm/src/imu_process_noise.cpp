#include "obscal/stm/imu_process_noise.h"

#include <cmath>
#include <string>

#include "gauss_legendre.h"
#include "obscal/core/errors.h"
#include "obscal/stm/imu_error_dynamics.h"
#include "obscal/stm/imu_state_transition.h"

namespace obscal {
namespace {

void requireDensity(double value, const char* name) {
  if (!std::isfinite(value) || value < 0.0) {
    throw InvalidArgument(std::string("ImuNoiseParameters: ") + name + " must be finite and >= 0, got " +
                          std::to_string(value));
  }
}

}  // namespace

void ImuNoiseParameters::validate() const {
  requireDensity(gyroscope_noise_density, "gyroscope_noise_density");
  requireDensity(accelerometer_noise_density, "accelerometer_noise_density");
  requireDensity(gyroscope_random_walk, "gyroscope_random_walk");
  requireDensity(accelerometer_random_walk, "accelerometer_random_walk");
}

ImuNoiseMatrix ImuNoiseParameters::continuousNoiseDensity() const {
  validate();
  using I = ImuIndex;
  ImuNoiseMatrix Qc = ImuNoiseMatrix::Zero();
  Qc.diagonal().segment<3>(I::kNoiseGyro).setConstant(gyroscope_noise_density * gyroscope_noise_density);
  Qc.diagonal().segment<3>(I::kNoiseAccel).setConstant(accelerometer_noise_density * accelerometer_noise_density);
  Qc.diagonal().segment<3>(I::kNoiseBiasGyro).setConstant(gyroscope_random_walk * gyroscope_random_walk);
  Qc.diagonal().segment<3>(I::kNoiseBiasAccel).setConstant(accelerometer_random_walk * accelerometer_random_walk);
  return Qc;
}

ImuErrorMatrix imuDiscreteProcessNoise(const ImuState& x, const ImuSample& u, double dt_s,
                                       const ImuNoiseParameters& noise, const Eigen::Vector3d& g_a) {
  if (!(dt_s >= 0.0) || !std::isfinite(dt_s)) throw InvalidArgument("imuDiscreteProcessNoise: dt must be >= 0");
  const ImuNoiseMatrix Qc = noise.continuousNoiseDensity();
  ImuErrorMatrix Qd = ImuErrorMatrix::Zero();
  for (const detail::QuadratureNode& node : detail::gaussLegendre4(dt_s)) {
    const ImuState xs = propagateImuState(x, u, node.s, g_a);
    ImuNoiseJacobian L;
    imuErrorDynamics(xs, g_a, nullptr, &L);
    // Phi(t + h, t + s) L(s): noise entering at s is carried to the end of the interval.
    const ImuNoiseJacobian PhiL = imuIntervalTransition(xs, u, dt_s - node.s, g_a) * L;
    Qd += node.weight * PhiL * Qc * PhiL.transpose();
  }
  return 0.5 * (Qd + Qd.transpose());
}

std::vector<ImuErrorMatrix> imuDiscreteProcessNoise(const ImuNominalTrajectory& trajectory,
                                                    const ImuNoiseParameters& noise) {
  trajectory.validate();
  std::vector<ImuErrorMatrix> out;
  out.reserve(trajectory.samples.size());
  for (std::size_t k = 0; k < trajectory.samples.size(); ++k) {
    out.push_back(imuDiscreteProcessNoise(trajectory.states[k], trajectory.samples[k], trajectory.intervalDuration(k),
                                          noise, trajectory.g_a));
  }
  return out;
}

}  // namespace obscal
