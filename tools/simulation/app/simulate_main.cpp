// obscal_simulate: synthetic data with known extrinsic and time offset for every motion type.
// Exit codes: 0 success, 1 an output could not be written, 2 bad usage or input.
#include "obscal/io/guarded_main.h"
#include <filesystem>
#include <iostream>
#include <system_error>

#include "obscal/core/errors.h"
#include "obscal/simulation/imu_csv_writer.h"
#include "obscal/simulation/truth_yaml_writer.h"
#include "obscal/simulation/tum_writer.h"
#include "simulate_cli.h"
#ifdef OBSCAL_WITH_ROS
#include "obscal/simulation/bag_writer.h"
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

void run(const obscal::simulation::SimulateCommand& command) {
  namespace sim = obscal::simulation;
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
               "T_bc and time offset tau_bc, for every motion type of the observability analysis."};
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
