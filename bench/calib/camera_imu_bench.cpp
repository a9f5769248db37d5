// camera_imu_bench: the camera-IMU benchmarks of issue 14. Prints plain-text tables:
//   bound     the Cramer-Rao bound (camera_imu_cramer_rao.h) beside the calibrator's own covariance
//             on noise-free data at the truth (they agree when the estimator's model is efficient);
//   accuracy  Monte Carlo over seeds (motion and noise drawn from each): per block RMSE, the mean
//             reported sigma, the root mean of the runs' bounds, RMSE / CRB, NEES against its 95 %
//             band, the fraction of runs trusted; one run with the split-half check for its cost;
//   pipeline  detection time per rendered 752 x 480 image (median, p90), calibration time of 60 s of
//             20 Hz images + 200 Hz IMU (projected corners), total = images x detection + calibration,
//             and the real-time factor, with and without the split-half check.
// Not a test (no ctest): run the Release build. Every seed is fixed.
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <tuple>
#include <vector>

#include <CLI/CLI.hpp>

#include "camera_imu_cramer_rao.h"
#include "obscal/vision/target_detector.h"
#include "statistics.h"

namespace obscal::bench {
namespace {

using Vector7d = Eigen::Matrix<double, 7, 1>;
using Matrix7d = Eigen::Matrix<double, 7, 7>;

struct Block {
  const char* name;
  int offset;
  int size;
  double unit;  // printed value = value * unit
  const char* unit_name;
};
constexpr Block kBlocks[] = {{"rotation", 0, 3, 180.0 / M_PI, "deg"},
                             {"translation", 3, 3, 1e3, "mm"},
                             {"time offset", 6, 1, 1e3, "ms"}};

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The process's CPU seconds (user + system, all threads): on this shared 2-core machine the wall
// time scatters with the other engineers' builds, the CPU time much less.
double cpuSeconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  auto s = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
  return s(usage.ru_utime) + s(usage.ru_stime);
}

// Estimate minus truth in the covariance's tangent (dphi_bc, dr_cb_b, dtau), C_est = Exp(dphi) C_true.
Vector7d calibrationError(const CalibrationEstimate& e, const simulation::SensorExtrinsic& truth) {
  Vector7d error;
  error << (e.T_bc.rotation() * truth.T_bc.rotation().inverse()).Log(),
      e.T_bc.translation() - truth.T_bc.translation(), e.tau_bc_s - truth.tau_bc_s;
  return error;
}

// Root of the summed per-axis variances of a block: the RMS length of its error vector.
double blockNorm(const Vector7d& squares, const Block& b) { return std::sqrt(squares.segment(b.offset, b.size).sum()); }

void runBoundCheck(double duration_s, double pixel_sigma_px) {
  const simulation::CameraImuOptions noisy = cameraImuOptions(duration_s, 1);
  simulation::CameraImuOptions noise_free = noisy;
  noise_free.imu.noise.gyroscope_noise_density = noise_free.imu.noise.gyroscope_random_walk = 0.0;
  noise_free.imu.noise.accelerometer_noise_density = noise_free.imu.noise.accelerometer_random_walk = 0.0;
  const simulation::CameraImuRecording exact = simulation::simulateCameraImu(noise_free);
  const std::vector<ProjectedImage> images = projectedImages(exact, 0.0, 1);
  // The noise levels the noisy recording has: the factors weigh the exact data as they would it.
  CalibratorOptions options = calibratorOptions(noisy, pixel_sigma_px);
  options.consistency_check = false;
  const Matrix7d bound = cameraImuCramerRao(exact, images, options);
  const CalibrationEstimate e = calibrate(exact, images, options);
  std::printf("\n## Cramer-Rao bound against the calibrator's covariance on noise-free data at the truth "
              "(%.0f s, %zu images, seed 1)\n",
              duration_s, images.size());
  if (!e.valid) {
    std::printf("calibrator: invalid estimate (%s)\n", e.status.c_str());
    return;
  }
  std::printf("%-12s %-5s %14s %14s %10s %14s\n", "block", "axis", "CRB sigma", "reported", "ratio", "error");
  const Vector7d error = calibrationError(e, exact.options().extrinsic);
  for (const Block& b : kBlocks) {
    for (int a = 0; a < b.size; ++a) {
      const int i = b.offset + a;
      const double crb = std::sqrt(bound(i, i)), reported = std::sqrt(e.covariance(i, i));
      std::printf("%-12s %-5d %10.5f %-3s %10.5f %-3s %10.3f %10.5f %-3s\n", b.name, a, crb * b.unit, b.unit_name,
                  reported * b.unit, b.unit_name, reported / crb, error(i) * b.unit, b.unit_name);
    }
  }
}

void runMonteCarlo(int runs, double duration_s, double pixel_sigma_px) {
  Vector7d squared = Vector7d::Zero(), reported = Vector7d::Zero(), bound = Vector7d::Zero();
  std::vector<double> nees_total;
  std::vector<std::vector<double>> nees(3);
  std::vector<int> trusted(3, 0);
  int valid = 0;
  double calibrate_s = 0.0, bound_s = 0.0;
  for (int k = 0; k < runs; ++k) {
    const auto seed = static_cast<std::uint32_t>(100 + k);
    const simulation::CameraImuRecording recording = simulation::simulateCameraImu(cameraImuOptions(duration_s, seed));
    const std::vector<ProjectedImage> images = projectedImages(recording, pixel_sigma_px, seed);
    CalibratorOptions options = calibratorOptions(recording.options(), pixel_sigma_px);
    options.consistency_check = false;
    auto start = std::chrono::steady_clock::now();
    const CalibrationEstimate e = calibrate(recording, images, options);
    calibrate_s += secondsSince(start);
    if (!e.valid) continue;
    ++valid;
    start = std::chrono::steady_clock::now();
    bound += cameraImuCramerRao(recording, images, options).diagonal();
    bound_s += secondsSince(start);
    const Vector7d error = calibrationError(e, recording.options().extrinsic);
    squared += error.cwiseAbs2();
    reported += e.covariance.diagonal();
    nees_total.push_back(error.dot(e.covariance.ldlt().solve(error)));
    for (int b = 0; b < 3; ++b) {
      const Block& block = kBlocks[b];
      const Eigen::VectorXd eb = error.segment(block.offset, block.size);
      const Eigen::MatrixXd Pb = e.covariance.block(block.offset, block.offset, block.size, block.size);
      nees[b].push_back(eb.dot(Pb.ldlt().solve(eb)));
      for (const ParameterReport& p : e.parameters) {
        if (p.offset == block.offset && p.trusted) ++trusted[b];
      }
    }
  }
  const double n = std::max(valid, 1);
  std::printf("\n## Monte Carlo: %d runs of %.0f s target wave (seeds 100..%d: motion and noise), 20 Hz images "
              "with %.2f px pixel noise, 200 Hz IMU at EuRoC's densities, split-half check off\n",
              runs, duration_s, 100 + runs - 1, pixel_sigma_px);
  std::printf("valid estimates: %d of %d; mean time per run: calibration %.2f s, bound %.2f s\n", valid, runs,
              calibrate_s / runs, bound_s / n);
  std::printf("%-12s %12s %14s %12s %10s %9s %18s %9s\n", "block", "RMSE", "mean sigma", "CRB sigma", "RMSE/CRB",
              "NEES", "95 % band", "trusted");
  for (int b = 0; b < 3; ++b) {
    const Block& block = kBlocks[b];
    // RMSE / CRB: the mean of the per-axis ratios (each axis's RMSE over the root mean of its bounds).
    const double ratio = ((squared / n).cwiseSqrt().segment(block.offset, block.size).array() /
                          (bound / n).cwiseSqrt().segment(block.offset, block.size).array())
                             .mean();
    const double dof = block.size * n;
    std::printf("%-12s %8.4f %-3s %10.4f %-3s %8.4f %-3s %10.2f %9.2f    [%5.2f, %5.2f] %6.0f %%\n", block.name,
                blockNorm(squared / n, block) * block.unit, block.unit_name,
                blockNorm(reported / n, block) * block.unit, block.unit_name,
                blockNorm(bound / n, block) * block.unit, block.unit_name, ratio, mean(nees[b]),
                chiSquareQuantile(dof, -kZ975) / n, chiSquareQuantile(dof, kZ975) / n, 100.0 * trusted[b] / runs);
  }
  std::printf("NEES (7 dof) %.2f, 95 %% band of the mean over %d runs [%.2f, %.2f]\n", mean(nees_total), valid,
              chiSquareQuantile(7.0 * n, -kZ975) / n, chiSquareQuantile(7.0 * n, kZ975) / n);
}

struct DetectionTimes {
  double median_ms = 0.0, p90_ms = 0.0;          // wall
  double cpu_median_ms = 0.0, cpu_p90_ms = 0.0;  // CPU
  int frames = 0, accepted = 0;
};

DetectionTimes detectionTimes(const simulation::CameraImuRecording& recording, int frames,
                              const vision::TargetDetectorOptions& detector_options) {
  vision::TargetDetector detector(recording.options().target, detector_options);
  std::vector<double> ms, cpu_ms;
  DetectionTimes out;
  for (int k = 0; k < frames; ++k) {
    const std::size_t i = recording.frameCount() * static_cast<std::size_t>(k) / static_cast<std::size_t>(frames);
    const simulation::CameraFrame frame = recording.frame(i);  // rendering is not timed
    const auto start = std::chrono::steady_clock::now();
    const double cpu_start = cpuSeconds();
    const vision::TargetDetection detection = detector.detect(frame.rendered.image);
    cpu_ms.push_back(1e3 * (cpuSeconds() - cpu_start));
    ms.push_back(1e3 * secondsSince(start));
    out.accepted += detection.accepted();
  }
  out.frames = frames;
  out.median_ms = quantile(ms, 0.5);
  out.p90_ms = quantile(ms, 0.9);
  out.cpu_median_ms = quantile(cpu_ms, 0.5);
  out.cpu_p90_ms = quantile(cpu_ms, 0.9);
  return out;
}

void runPipeline(int detection_frames, double pixel_sigma_px) {
  const double duration_s = 60.0;
  const simulation::CameraImuRecording recording = simulation::simulateCameraImu(cameraImuOptions(duration_s, 7));
  const DetectionTimes d = detectionTimes(recording, detection_frames, {});
  vision::TargetDetectorOptions decimated;
  decimated.quad_decimate = 2.0;
  const DetectionTimes d2 = detectionTimes(recording, detection_frames, decimated);
  const std::vector<ProjectedImage> images = projectedImages(recording, pixel_sigma_px, 7);
  const simulation::SimulatedCamera& camera = recording.options().camera;
  std::printf("\n## Pipeline: %.0f s of %.0f Hz images (%zu frames, %d x %d, AprilGrid 6 x 6) + %.0f Hz IMU "
              "(%zu samples), one process\n",
              duration_s, recording.options().image_rate_hz, recording.frameCount(), camera.width, camera.height,
              recording.options().imu.rate_hz, recording.imu().size());
  std::printf("detection per image over %d rendered frames of the wave (%d accepted), render time excluded:\n"
              "  wall median %.2f ms, p90 %.2f ms; CPU median %.2f ms, p90 %.2f ms\n",
              d.frames, d.accepted, d.median_ms, d.p90_ms, d.cpu_median_ms, d.cpu_p90_ms);
  std::printf("  quad_decimate 2 (not used below): wall median %.2f ms, CPU median %.2f ms (%d accepted)\n",
              d2.median_ms, d2.cpu_median_ms, d2.accepted);
  std::printf("total = %zu x median detection + calibration; real-time factor = %.0f s / total\n",
              recording.frameCount(), duration_s);
  std::printf("%-28s %-5s %12s %14s %10s %12s\n", "run", "clock", "detection s", "calibration s", "total s",
              "x real time");
  const double frames = static_cast<double>(recording.frameCount());
  for (bool check : {false, true}) {
    CalibratorOptions options = calibratorOptions(recording.options(), pixel_sigma_px);
    options.consistency_check = check;
    const auto start = std::chrono::steady_clock::now();
    const double cpu_start = cpuSeconds();
    const CalibrationEstimate e = calibrate(recording, images, options);
    const double cpu_s = cpuSeconds() - cpu_start, wall_s = secondsSince(start);
    const char* name = check ? "with the split-half check" : "without the split-half check";
    for (const auto& [clock, detection_s, calibration_s] :
         {std::tuple{"wall", 1e-3 * d.median_ms * frames, wall_s}, std::tuple{"CPU", 1e-3 * d.cpu_median_ms * frames, cpu_s}}) {
      const double total = detection_s + calibration_s;
      std::printf("%-28s %-5s %12.2f %14.2f %10.2f %12.2f%s\n", name, clock, detection_s, calibration_s, total,
                  duration_s / total, e.valid ? "" : "  (invalid estimate)");
    }
  }
}

}  // namespace
}  // namespace obscal::bench

int main(int argc, char** argv) {
  CLI::App app{"camera_imu_bench: camera-IMU accuracy against the Cramer-Rao bound, and pipeline time (issue 14)"};
  int runs = 20;
  double duration_s = 30.0;
  double bound_duration_s = 20.0;
  double pixel_sigma_px = 0.5;
  int detection_frames = 20;
  std::string section = "all";
  app.add_option("--runs", runs, "Monte Carlo runs")->check(CLI::PositiveNumber);
  app.add_option("--duration", duration_s, "seconds of each Monte Carlo recording")->check(CLI::Range(15.0, 600.0));
  app.add_option("--bound-duration", bound_duration_s, "seconds of the bound check's recording")
      ->check(CLI::Range(15.0, 600.0));
  app.add_option("--pixel-sigma", pixel_sigma_px, "pixel noise of the projected corners")
      ->check(CLI::Range(0.01, 10.0));
  app.add_option("--detection-frames", detection_frames, "rendered frames timed for detection")
      ->check(CLI::PositiveNumber);
  app.add_option("--section", section, "which section to run")
      ->check(CLI::IsMember({"all", "bound", "accuracy", "pipeline"}));
  CLI11_PARSE(app, argc, argv);
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  if (section == "all" || section == "bound") obscal::bench::runBoundCheck(bound_duration_s, pixel_sigma_px);
  if (section == "all" || section == "accuracy") obscal::bench::runMonteCarlo(runs, duration_s, pixel_sigma_px);
  if (section == "all" || section == "pipeline") obscal::bench::runPipeline(detection_frames, pixel_sigma_px);
  return 0;
}
