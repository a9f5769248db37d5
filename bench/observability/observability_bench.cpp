// observability_bench: time of one degeneracy check (checkWindow: build the system, SVD, Schur
// marginal, classification, explanations) per window, as a function of the window length, for
// configurations A (odometry exact, and with the calibrator's random walk: one body-pose error per
// sample eliminated in square-root form) and C. Not a test; prints a table, and the ratio of A with
// odometry noise to A exact. Run the Release build on an idle core.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "obscal/observability/degeneracy_check.h"

namespace {

// General 3-D motion sampled at 100 Hz: rotation about all axes, 3-axis translation. The twist has
// plausible magnitudes but is not the exact derivative of the poses: the timing does not depend on it.
std::vector<obscal::MotionSample> generalWindow(int poses) {
  std::vector<obscal::MotionSample> window;
  for (int i = 0; i < poses; ++i) {
    const double t = 0.01 * i;
    const Eigen::Vector3d phi(0.6 * std::sin(0.9 * t), 0.5 * std::sin(1.3 * t + 1.0), 0.4 * t);
    obscal::MotionSample s;
    s.t_ns = obscal::fromSeconds(t);
    s.T_ab = obscal::SE3(obscal::SO3::Exp(phi), Eigen::Vector3d(2.0 * std::sin(0.5 * t), 1.5 * std::sin(0.8 * t), t));
    s.twist.omega_ba_b = Eigen::Vector3d(0.54 * std::cos(0.9 * t), 0.65 * std::cos(1.3 * t + 1.0), 0.4);
    s.twist.v_ba_b = Eigen::Vector3d(std::cos(0.5 * t), 1.2 * std::cos(0.8 * t), 1.0);
    window.push_back(s);
  }
  return window;
}

double secondsPerCheck(const std::vector<obscal::MotionSample>& window, const obscal::DegeneracyOptions& options) {
  using Clock = std::chrono::steady_clock;
  int repetitions = 0;
  const Clock::time_point start = Clock::now();
  double elapsed = 0.0;
  volatile int sink = 0;
  while (elapsed < 0.3 || repetitions < 3) {
    sink = sink + obscal::checkWindow(window, options).analysis.rank;
    ++repetitions;
    elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  }
  return elapsed / repetitions;
}

}  // namespace

int main() {
  obscal::DegeneracyOptions a;
  a.T_bc = obscal::SE3(obscal::SO3::Exp(Eigen::Vector3d(0.1, 0.2, -0.3)), Eigen::Vector3d(0.3, -0.2, 0.15));
  obscal::DegeneracyOptions noisy = a;
  noisy.odometry_noise = {1e-3, 2e-3};  // CalibratorOptions' defaults
  obscal::DegeneracyOptions c = a;
  c.configuration = obscal::SensorConfiguration::kImuCamera;
  std::printf("observability_bench: time per checkWindow, general motion at 100 Hz\n");
  std::printf("%8s %14s %18s %10s %14s\n", "poses", "A [ms]", "A odo noise [ms]", "ratio", "C [ms]");
  for (int poses : {10, 30, 100, 300, 1000, 10000}) {
    const std::vector<obscal::MotionSample> window = generalWindow(poses);
    const double exact = secondsPerCheck(window, a);
    const double with_noise = secondsPerCheck(window, noisy);
    const double vins = poses <= 1000 ? 1e3 * secondsPerCheck(window, c) : NAN;  // C caps its frames in the tool
    std::printf("%8d %14.3f %18.3f %10.2f %14.3f\n", poses, 1e3 * exact, 1e3 * with_noise, with_noise / exact, vins);
  }
  return 0;
}
