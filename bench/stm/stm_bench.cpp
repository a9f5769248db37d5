// stm_bench: time to compute the IMU state transition matrices Phi(t_k, t_0) for every sample of
// 1 s of 200 Hz data, closed form (docs/derivations.md (D18)) versus RK4 integration of
// Phi_dot = F Phi (one step per sample interval); and the time per sample of IMU preintegration
// (increment, covariance and bias Jacobian, docs/derivations.md (D77)-(D81)) against the bare exact
// propagation step (propagateImuState) over the same samples. Each is run many times; the medians are printed.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "obscal/stm/imu_kinematics.h"
#include "obscal/stm/imu_preintegration.h"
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

// f() returns a number that depends on all of its work (keeps it observable to the optimiser).
template <typename F>
double medianMicroseconds(F&& f, int repetitions, double* checksum) {
  std::vector<double> times;
  times.reserve(static_cast<std::size_t>(repetitions));
  for (int i = 0; i < repetitions; ++i) {
    const auto start = std::chrono::steady_clock::now();
    const double result = f();
    const auto stop = std::chrono::steady_clock::now();
    *checksum += result;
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
  const double closed =
      medianMicroseconds([&] { return obscal::imuStateTransitions(nominal).back().sum(); }, kRepetitions, &checksum);
  const double integrated = medianMicroseconds(
      [&] { return obscal::imuStateTransitionsIntegrated(nominal, 1).back().sum(); }, kRepetitions, &checksum);
  const std::size_t intervals = nominal.samples.size();
  const double propagated = medianMicroseconds([&] {
    obscal::ImuState x = x0;
    for (std::size_t k = 0; k < intervals; ++k) {
      x = obscal::propagateImuState(x, nominal.samples[k], nominal.intervalDuration(k), nominal.g_a);
    }
    return x.r_ba_a().sum();
  }, kRepetitions, &checksum);
  const double preintegrated = medianMicroseconds([&] {
    obscal::ImuPreintegration pre(x0.b_gyro, x0.b_accel, obscal::ImuNoiseDensities{1e-3, 1e-4, 1e-2, 1e-3});
    for (std::size_t k = 0; k < intervals; ++k) pre.integrate(nominal.samples[k], nominal.intervalDuration(k));
    return pre.deltaPosition().sum() + pre.covariance().sum() + pre.biasJacobian().sum();
  }, kRepetitions, &checksum);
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
  std::printf("IMU preintegration over the same 200 intervals, median of %d runs\n", kRepetitions);
  std::printf("  per sample, increment + covariance + bias Jacobian: %9.3f us\n", preintegrated / intervals);
  std::printf("  per sample, bare exact step (propagateImuState):    %9.3f us\n", propagated / intervals);
  std::printf("  ratio preintegration / exact step:                  %9.2f\n", preintegrated / propagated);
  std::printf("  (checksum %g)\n", checksum);
  return 0;
}
