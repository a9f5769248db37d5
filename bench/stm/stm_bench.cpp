// stm_bench: time to compute the IMU state transition matrices Phi(t_k, t_0) for every sample of
// 1 s of 200 Hz data, closed form (docs/derivations.md (D18)) versus RK4 integration of
// Phi_dot = F Phi (one step per sample interval). Each is run many times; the medians are printed.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "obscal/stm/imu_state_transition.h"

namespace {

std::vector<obscal::StampedImuSample> oneSecondAt200Hz() {
  std::vector<obscal::StampedImuSample> samples;
  for (int k = 0; k <= 200; ++k) {
    const double t = k / 200.0;
    obscal::StampedImuSample s;
    s.t_ns = obscal::fromSeconds(t);
    s.sample.gyro = Eigen::Vector3d(0.8 * std::sin(1.3 * t), 0.6 * std::cos(0.7 * t) + 0.3, 0.9 * std::sin(2.1 * t));
    s.sample.accel = Eigen::Vector3d(1.5 * std::sin(0.9 * t), 2.0 * std::cos(1.7 * t), 9.8 + 1.2 * std::sin(1.1 * t));
    samples.push_back(s);
  }
  return samples;
}

template <typename F>
double medianMicroseconds(F&& f, int repetitions, double* checksum) {
  std::vector<double> times;
  times.reserve(static_cast<std::size_t>(repetitions));
  for (int i = 0; i < repetitions; ++i) {
    const auto start = std::chrono::steady_clock::now();
    const std::vector<obscal::ImuErrorMatrix> Phis = f();
    const auto stop = std::chrono::steady_clock::now();
    *checksum += Phis.back().sum();  // keeps the work observable to the optimiser
    times.push_back(std::chrono::duration<double, std::micro>(stop - start).count());
  }
  std::nth_element(times.begin(), times.begin() + repetitions / 2, times.end());
  return times[static_cast<std::size_t>(repetitions / 2)];
}

}  // namespace

int main() {
  obscal::ImuState x0;
  x0.X_ab = obscal::SE23(obscal::SO3::Exp(Eigen::Vector3d(0.3, -0.2, 0.5)), Eigen::Vector3d(1.0, 0.5, -0.2),
                         Eigen::Vector3d(3.0, -2.0, 1.0));
  const obscal::ImuNominalTrajectory nominal = obscal::propagateImu(x0, oneSecondAt200Hz());
  constexpr int kRepetitions = 301;
  double checksum = 0.0;
  const double closed = medianMicroseconds([&] { return obscal::imuStateTransitions(nominal); }, kRepetitions, &checksum);
  const double integrated =
      medianMicroseconds([&] { return obscal::imuStateTransitionsIntegrated(nominal, 1); }, kRepetitions, &checksum);
  const double difference =
      (obscal::imuStateTransitions(nominal).back() - obscal::imuStateTransitionsIntegrated(nominal, 1).back())
          .cwiseAbs()
          .maxCoeff();
  std::printf("IMU STM over 1 s at 200 Hz (200 intervals, Phi(t_k, t_0) for every k), median of %d runs\n",
              kRepetitions);
  std::printf("  closed form (4-point Gauss-Legendre per interval): %10.1f us\n", closed);
  std::printf("  RK4 integration of Phi_dot = F Phi (1 step/int.): %10.1f us\n", integrated);
  std::printf("  ratio integration / closed form:                  %10.2f\n", integrated / closed);
  std::printf("  max |Phi_closed - Phi_rk4| at t = 1 s:            %10.3g\n", difference);
  std::printf("  (checksum %g)\n", checksum);
  return 0;
}
