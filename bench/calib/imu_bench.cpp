#include "imu_bench.h"

#include <sys/resource.h>

#include <cmath>
#include <cstdio>

#include "calibration_data.h"
#include "statistics.h"

namespace obscal::bench {
namespace {

double cpuSeconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  auto s = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
  return s(usage.ru_utime) + s(usage.ru_stime);
}

test::CalibrationCase imuCase(double duration_s, std::uint32_t seed) {
  test::CalibrationCase c;
  c.imu_body = true;
  c.duration_s = duration_s;
  c.seed = seed;
  return c;
}

CalibrationEstimate calibrate(const test::CalibrationCase& c, const simulation::SimulatedData& data,
                              bool consistency_check) {
  CalibratorOptions options = test::optionsFor(c);
  options.consistency_check = consistency_check;
  Calibrator calibrator(options);
  test::feed(calibrator, c, data);
  return calibrator.estimate();
}

Eigen::VectorXd errorOf(const CalibrationEstimate& e, const test::CalibrationCase& c) {
  Eigen::VectorXd error(7);
  error << (e.T_bc.rotation() * c.T_bc.rotation().inverse()).Log(), e.T_bc.translation() - c.T_bc.translation(),
      e.tau_bc_s - c.tau_bc_s;
  return error;
}

// The Cramer-Rao bound of the calibrator's model: its marginal covariance of the calibration at the
// truth, i.e. from noise-free data with the true noise levels in the options (the information of
// an unbiased estimator's model does not depend on the realised noise, only on the state).
Eigen::MatrixXd cramerRaoBound(const test::CalibrationCase& noisy) {
  test::CalibrationCase exact = noisy;
  exact.global_rotation_sigma_rad = 0.0;
  exact.global_position_sigma_m = 0.0;
  exact.imu_noise.gyroscope_noise_density = exact.imu_noise.gyroscope_random_walk = 0.0;
  exact.imu_noise.accelerometer_noise_density = exact.imu_noise.accelerometer_random_walk = 0.0;
  CalibratorOptions options = test::optionsFor(noisy);
  options.consistency_check = false;
  Calibrator calibrator(options);
  test::feed(calibrator, exact, test::simulateCase(exact));
  return calibrator.estimate().covariance;
}

void runMonteCarlo(int runs) {
  const double duration_s = 40.0;
  // Every run has its own motion (the seed draws it too), hence its own bound: the RMSE is compared
  // with the root mean of the runs' bounds.
  Eigen::VectorXd bound_sum = Eigen::VectorXd::Zero(7);
  Eigen::VectorXd squared = Eigen::VectorXd::Zero(7);
  std::vector<double> nees;
  int valid = 0;
  for (int k = 0; k < runs; ++k) {
    const test::CalibrationCase c = imuCase(duration_s, static_cast<std::uint32_t>(1000 + k));
    const CalibrationEstimate e = calibrate(c, test::simulateCase(c), false);
    if (!e.valid || !e.allTrusted()) continue;
    ++valid;
    bound_sum += cramerRaoBound(c).diagonal();
    const Eigen::VectorXd error = errorOf(e, c);
    squared += error.cwiseAbs2();
    nees.push_back(error.dot(e.covariance.ldlt().solve(error)));
  }
  const double n = std::max(valid, 1);
  const Eigen::VectorXd rmse = (squared / n).cwiseSqrt();
  const Eigen::VectorXd bound = (bound_sum / n).cwiseSqrt();
  auto ratio = [&](int offset, int size) {
    return (rmse.segment(offset, size).array() / bound.segment(offset, size).array()).mean();
  };
  const double lo = chiSquareQuantile(7.0 * n, -kZ975) / n, hi = chiSquareQuantile(7.0 * n, kZ975) / n;
  std::printf("\n## IMU + global pose: Monte Carlo (%d runs of %.0f s general motion, 200 Hz IMU at EuRoC's densities, "
              "20 Hz poses 2 mrad / 5 mm)\n",
              runs, duration_s);
  std::printf("valid and trusted runs: %d of %d\n", valid, runs);
  std::printf("RMSE / CRB  rotation %.2f  translation %.2f  time offset %.2f   (aim 1.2)\n", ratio(0, 3), ratio(3, 3),
              ratio(6, 1));
  std::printf("RMSE        rotation %.4f deg  translation %.2f mm  time offset %.3f ms\n",
              rmse.head<3>().norm() * 180.0 / M_PI, rmse.segment<3>(3).norm() * 1e3, rmse(6) * 1e3);
  std::printf("CRB sigma   rotation %.4f deg  translation %.2f mm  time offset %.3f ms\n",
              bound.head<3>().norm() * 180.0 / M_PI, bound.segment<3>(3).norm() * 1e3, bound(6) * 1e3);
  std::printf("mean NEES (7 dof) %.2f, 95 %% band [%.2f, %.2f]\n", mean(nees), lo, hi);
}

void runSpeed(double duration_s) {
  const test::CalibrationCase c = imuCase(duration_s, 7);
  const simulation::SimulatedData data = test::simulateCase(c);
  std::printf("\n## IMU + global pose: speed (%.0f s of 200 Hz IMU with 20 Hz poses, one thread)\n", duration_s);
  std::printf("%-34s %10s %14s\n", "run", "CPU s", "x real time");
  for (bool check : {false, true}) {
    const double start = cpuSeconds();
    const CalibrationEstimate e = calibrate(c, data, check);
    const double cpu = cpuSeconds() - start;
    std::printf("%-34s %10.2f %14.1f%s\n", check ? "with the split-half check" : "without the split-half check", cpu,
                duration_s / cpu, e.valid ? "" : "  (invalid estimate)");
  }
}

}  // namespace

void runImuBench(int runs, double speed_duration_s) {
  runSpeed(speed_duration_s);
  runMonteCarlo(runs);
}

}  // namespace obscal::bench
