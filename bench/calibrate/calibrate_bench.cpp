// calibrate_bench: how much slower than reading a bag is calibrating from it? Simulates 10 minutes
// of general motion (odometry 100 Hz, global pose 20 Hz, GPS 10 Hz, IMU 200 Hz), writes the bag,
// then times (a) reading the two topics obscal_calibrate uses with the rosbag API, deserialising
// every message, and (b) the obscal_calibrate executable end to end (process start, bag reading,
// calibration, result file). Prints the best of several runs of each and their ratio, for the
// global-pose pair and the GPS pair. Run the Release build on an otherwise idle machine.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/NavSatFix.h>

#include "obscal/simulation/bag_writer.h"

namespace {

using Clock = std::chrono::steady_clock;
constexpr int kRepetitions = 3;
constexpr double kDurationS = 600.0;

double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// Reads and deserialises every message of the two topics; returns how many were read.
std::size_t readTopics(const std::string& path, const std::string& local, const std::string& global) {
  rosbag::Bag bag(path, rosbag::bagmode::Read);
  rosbag::View view(bag, rosbag::TopicQuery(std::vector<std::string>{local, global}));
  std::size_t messages = 0;
  for (const rosbag::MessageInstance& m : view) {
    // instantiate() deserialises the message: the work every reader of the bag must do.
    const bool read = m.instantiate<nav_msgs::Odometry>() || m.instantiate<geometry_msgs::PoseStamped>() ||
                      m.instantiate<sensor_msgs::NavSatFix>();
    messages += read ? 1 : 0;
  }
  return messages;
}

int runCalibrate(const std::string& arguments) {
  const int status = std::system((std::string(OBSCAL_CALIBRATE_EXE) + " " + arguments + " -q").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

void benchPair(const std::string& bag, const std::string& local, const std::string& global, const std::string& output) {
  double read_s = 1e300, calibrate_s = 1e300;
  std::size_t messages = 0;
  int exit_code = -1;
  for (int k = 0; k < kRepetitions; ++k) {
    Clock::time_point start = Clock::now();
    messages = readTopics(bag, local, global);
    read_s = std::min(read_s, secondsSince(start));
    start = Clock::now();
    exit_code = runCalibrate("--bag " + bag + " --local-topic " + local + " --global-topic " + global + " -o " + output);
    calibrate_s = std::min(calibrate_s, secondsSince(start));
  }
  std::printf("%-8s %-14s %9zu %11.3f %14.3f %8.1f %6d\n", local.c_str(), global.c_str(), messages, read_s, calibrate_s,
              calibrate_s / read_s, exit_code);
}

}  // namespace

int main() {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("obscal_calibrate_bench_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string bag = (dir / "ten_minutes.bag").string();

  obscal::simulation::Scenario scenario;
  scenario.motion.duration_s = kDurationS;
  scenario.seed = 11;
  scenario.extrinsic.T_bc = obscal::SE3(obscal::SO3::Exp(Eigen::Vector3d(0.1, -0.2, 0.7)), Eigen::Vector3d(0.2, -0.1, 0.3));
  scenario.extrinsic.tau_bc_s = 0.015;
  scenario.local_pose.noise = {Eigen::Vector3d::Constant(1e-3), Eigen::Vector3d::Constant(1e-3)};
  scenario.global_pose.noise = {Eigen::Vector3d::Constant(5e-4), Eigen::Vector3d::Constant(5e-4)};
  scenario.global_position.noise_m = Eigen::Vector3d::Constant(0.02);
  Clock::time_point start = Clock::now();
  const obscal::simulation::SimulatedData data = obscal::simulation::simulate(scenario);
  obscal::simulation::writeBag(bag, scenario, data);
  std::printf("calibrate_bench: %.0f s of general motion, bag %.1f MB (with IMU), written in %.2f s; best of %d runs\n\n",
              kDurationS, static_cast<double>(fs::file_size(bag)) / 1e6, secondsSince(start), kRepetitions);

  std::printf("%-8s %-14s %9s %11s %14s %8s %6s\n", "local", "global", "messages", "read [s]", "calibrate [s]", "ratio",
              "exit");
  benchPair(bag, "/odom", "/global/pose", (dir / "result_pose.yaml").string());
  benchPair(bag, "/odom", "/gps/fix", (dir / "result_gps.yaml").string());
  fs::remove_all(dir);
  return 0;
}
