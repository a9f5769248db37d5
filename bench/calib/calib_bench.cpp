// calib_bench: the benchmarks of issue 5 for the sliding-window calibrator. Prints plain-text tables:
//   accuracy  Monte Carlo RMSE against the Cramer-Rao bound, NEES against its chi-square bounds;
//   handeye   error against OpenCV's hand-eye methods at time offsets of 0, 20 and 50 ms;
//   speed     update latency per window size, throughput, peak memory, flatness over a long run;
//   imu       the IMU as the body (issue 12): Monte Carlo RMSE against the Cramer-Rao bound and
//             NEES, and the speed on 10 minutes of 200 Hz IMU with 20 Hz poses;
//   drift     issue 10's simulated drift cases against their Cramer-Rao bounds, a relative-motion
//             hand-eye fit and OpenCV beside them, then both estimators on EuRoC V1_02.
// Not a test (no ctest): run the Release build. Every seed is fixed; --quick shortens every section.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>

#include <CLI/CLI.hpp>

#include "accuracy_bench.h"
#include "drift_bench.h"
#include "hand_eye_bench.h"
#include "imu_bench.h"
#include "speed_bench.h"

int main(int argc, char** argv) {
  CLI::App app{"calib_bench: accuracy, hand-eye comparison and speed of the obscal calibrator"};
  int runs = 100;
  int hand_eye_runs = 10;
  int pairs = 200;
  double latency_duration_s = 120.0;
  double throughput_duration_s = 600.0;
  int drift_runs = 100;
  int drift_first_seed = 1;
  int imu_runs = 100;
  double imu_speed_duration_s = 600.0;
  double drift_duration_s = 60.0;
  std::string drift_case = "all";
  std::string data_dir = OBSCAL_BENCH_SHARED_DATA_DIR;
  bool quick = false;
  std::string section = "all";
  app.add_option("--runs", runs, "Monte Carlo runs of the accuracy section")->check(CLI::PositiveNumber);
  app.add_option("--hand-eye-runs", hand_eye_runs, "runs per time offset of the hand-eye section")
      ->check(CLI::PositiveNumber);
  app.add_option("--pairs", pairs, "pose pairs given to cv::calibrateHandEye")->check(CLI::Range(3, 100000));
  app.add_option("--latency-duration", latency_duration_s, "seconds of data per window size")
      ->check(CLI::PositiveNumber);
  app.add_option("--throughput-duration", throughput_duration_s, "seconds of data of the throughput run")
      ->check(CLI::Range(30.0, 1e5));
  app.add_option("--drift-runs", drift_runs, "Monte Carlo runs per case of the drift section")
      ->check(CLI::PositiveNumber);
  app.add_option("--drift-first-seed", drift_first_seed,
                 "first noise and drift seed of the drift section's runs (a second set shows a table's scatter)")
      ->check(CLI::Range(1, 1000000));
  app.add_option("--drift-duration", drift_duration_s, "seconds of data per drift run")->check(CLI::Range(20.0, 1e4));
  app.add_option("--drift-case", drift_case, "only this drift case")
      ->check(CLI::IsMember({"all", "world", "scale", "white", "slow"}));
  app.add_option("--imu-runs", imu_runs, "Monte Carlo runs of the imu section")->check(CLI::PositiveNumber);
  app.add_option("--imu-speed-duration", imu_speed_duration_s, "seconds of data of the imu section's speed run")
      ->check(CLI::Range(30.0, 1e5));
  app.add_option("--data-dir", data_dir, "the shared data directory (EuRoC V1_02 under evo/)");
  app.add_flag("--quick", quick, "20 runs (also per drift case), 3 hand-eye runs, 60 s latency and 120 s throughput data");
  app.add_option("--section", section, "which section to run")
      ->check(CLI::IsMember({"all", "accuracy", "handeye", "speed", "drift", "imu"}));
  CLI11_PARSE(app, argc, argv);
  if (quick) {
    runs = std::min(runs, 20);
    drift_runs = std::min(drift_runs, 20);
    imu_runs = std::min(imu_runs, 20);
    imu_speed_duration_s = std::min(imu_speed_duration_s, 120.0);
    hand_eye_runs = std::min(hand_eye_runs, 3);
    latency_duration_s = std::min(latency_duration_s, 60.0);
    throughput_duration_s = std::min(throughput_duration_s, 120.0);
  }

  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // tables appear as each section finishes, also when piped
  const auto start = std::chrono::steady_clock::now();
  if (section == "all" || section == "accuracy") obscal::bench::runAccuracyBench(runs);
  if (section == "all" || section == "handeye") obscal::bench::runHandEyeBench(hand_eye_runs, pairs);
  if (section == "all" || section == "drift") {
    obscal::bench::runDriftBench(drift_runs, drift_first_seed, drift_duration_s, pairs, drift_case);
    obscal::bench::runV102Comparison(data_dir);
  }
  if (section == "all" || section == "imu") obscal::bench::runImuBench(imu_runs, imu_speed_duration_s);
  if (section == "all" || section == "speed") obscal::bench::runSpeedBench(latency_duration_s, throughput_duration_s);
  std::printf("\ncalib_bench finished in %.0f s\n",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return 0;
}
