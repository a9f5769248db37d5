// obscal_simulate: synthetic data with known extrinsic and time offset for every motion type.
// Exit codes: 0 success, 1 an output could not be written, 2 bad usage or input.
#include "obscal/io/guarded_main.h"
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <system_error>

#include "obscal/core/errors.h"
#include "obscal/io/atomic_file.h"
#include "obscal/simulation/camera_imu_folder_writer.h"
#include "obscal/simulation/imu_csv_writer.h"
#include "obscal/simulation/truth_yaml_writer.h"
#include "obscal/simulation/tum_writer.h"
#include "simulate_cli.h"
#ifdef OBSCAL_WITH_ROS
#include "obscal/simulation/bag_writer.h"
#include "obscal/simulation/camera_bag_writer.h"
#endif

namespace {

constexpr int kExitSuccess = 0;
constexpr int kExitWriteFailure = 1;
constexpr int kExitUsage = 2;

#ifdef OBSCAL_WITH_ROS
constexpr bool kBagAvailable = true;
#else
constexpr bool kBagAvailable = false;
#endif

// "rendering cam0 [####    ]  42%" on stderr when it is a terminal, redrawn when the percentage changes.
obscal::simulation::ProgressCallback renderingProgress(const std::string& what) {
  if (!::isatty(STDERR_FILENO)) return {};
  return [what, last = -1](std::size_t done, std::size_t total) mutable {
    const int percent = static_cast<int>(100 * done / total);
    if (percent == last) return;
    last = percent;
    const int filled = 40 * percent / 100;
    std::fprintf(stderr, "\rrendering %s [%.*s%*s] %3d%%", what.c_str(), filled,
                 "########################################", 40 - filled, "", percent);
    if (done == total) std::fprintf(stderr, "\n");
    std::fflush(stderr);
  };
}

void runCameraImu(const obscal::simulation::CameraImuCommand& command) {
  namespace sim = obscal::simulation;
  const sim::CameraImuRecording recording = sim::simulateCameraImu(command.options);
  if (!command.folder.empty()) {
    sim::writeCameraImuFolder(command.folder, recording, command.topics, renderingProgress(command.folder));
  }
#ifdef OBSCAL_WITH_ROS
  if (!command.camera_bag.empty()) {
    // The Kalibr files beside the bag: FILE-stem-camchain.yaml, ... (all or none).
    const std::filesystem::path bag(command.camera_bag);
    const std::string stem = (bag.parent_path() / bag.stem()).string();
    const sim::CameraImuSideFiles side = sim::cameraImuSideFiles(recording, command.topics);
    sim::writeCameraImuBag(command.camera_bag, recording, command.topics, renderingProgress(command.camera_bag));
    obscal::io::writeTextFilesAtomically({{stem + "-camchain.yaml", side.camchain},
                                          {stem + "-target.yaml", side.target},
                                          {stem + "-imu.yaml", side.imu},
                                          {stem + "-truth.yaml", side.truth}});
  }
#endif
}

void run(const obscal::simulation::SimulateCommand& command) {
  namespace sim = obscal::simulation;
  if (command.camera_imu) {
    runCameraImu(*command.camera_imu);
    return;
  }
  const std::filesystem::path directory(command.output_directory);
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error || !std::filesystem::is_directory(directory)) {
    throw obscal::InvalidArgument("--output: cannot create directory '" + command.output_directory + "'" +
                                  (error ? ": " + error.message() : std::string()));
  }
  const sim::SimulatedData data = sim::simulate(command.scenario);
  if (command.write_tum) {
    sim::writeTum((directory / "local_poses.tum").string(), data.local_poses);
    sim::writeTum((directory / "global_poses.tum").string(), data.global_poses);
    sim::writeEurocImu((directory / "imu0.csv").string(), data.imu);
  }
  if (command.write_truth) sim::writeTruthYaml((directory / "truth.yaml").string(), command.scenario, data.motion);
#ifdef OBSCAL_WITH_ROS
  if (command.write_bag) sim::writeBag((directory / "simulation.bag").string(), command.scenario, data);
#endif
}

}  // namespace

static int runTool(int argc, char** argv) {
  CLI::App app{"obscal_simulate: synthetic local odometry, global pose, GPS and IMU data with known extrinsic "
               "T_bc and time offset tau_bc, for every motion type of the observability analysis; with --camera-imu, "
               "a camera-IMU calibration recording of a target (images and IMU)."};
  obscal::simulation::SimulateArguments arguments;
  obscal::simulation::defineOptions(app, arguments);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --help-all are "errors" with exit code 0: print and succeed.
    return app.exit(e) == 0 ? kExitSuccess : kExitUsage;
  }
  try {
    run(obscal::simulation::toCommand(arguments, kBagAvailable));
  } catch (const obscal::InvalidArgument& e) {
    std::cerr << "obscal_simulate: error: " << e.what() << "\n";
    return kExitUsage;
  } catch (const obscal::Error& e) {
    std::cerr << "obscal_simulate: cannot write output: " << e.what() << "\n";
    return kExitWriteFailure;
  }
  return kExitSuccess;
}

int main(int argc, char** argv) {
  return obscal::io::guardedMain("obscal_simulate", [&] { return runTool(argc, argv); });
}
