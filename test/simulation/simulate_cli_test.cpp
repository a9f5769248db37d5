// obscal_simulate, run as a process: bad usage exits 2 naming the option, --help exits 0, the
// same seed gives byte-identical files, and imu0.csv holds the IMU samples of the tool's scenario.
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/wait.h>

#include <gtest/gtest.h>

#include "obscal/io/image_folder_source.h"
#include "obscal/io/imu_files.h"
#include "simulate_cli.h"
#include "test_directory.h"

namespace {

// Runs obscal_simulate with the arguments; returns its exit code and captures stderr+stdout.
int runSimulate(const std::string& arguments, const TestDirectory& directory, std::string* output = nullptr) {
  const std::string log = directory.file("log.txt");
  const std::string command = std::string(OBSCAL_SIMULATE_EXECUTABLE) + " " + arguments + " > " + log + " 2>&1";
  const int status = std::system(command.c_str());
  if (output != nullptr) {
    std::ifstream in(log);
    std::stringstream text;
    text << in.rdbuf();
    *output = text.str();
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(SimulateCliTest, BadUsageExitsTwoNamingTheOption) {
  const TestDirectory directory;
  const std::string out = " -o " + directory.file("out");
  struct Case {
    std::string arguments;
    std::string option;
  };
  for (const Case& c : {Case{"--motion spiral", "--motion"}, Case{"--duration -3", "--duration"},
                        Case{"--extrinsic '1 2 3'", "--extrinsic"}, Case{"--gps-noise 'a b c'", "--gps-noise"},
                        Case{"--gps-origin '95 0 0'", "--gps-origin"}, Case{"--no-such-option", "--no-such-option"},
                        Case{"--imu-rate 0", "--imu-rate"}}) {
    std::string output;
    EXPECT_EQ(runSimulate(c.arguments + out, directory, &output), 2) << c.arguments;
    EXPECT_NE(output.find(c.option), std::string::npos) << c.arguments << " printed: " << output;
  }
}

TEST(SimulateCliTest, HelpExitsZeroAndListsMotionTypes) {
  const TestDirectory directory;
  std::string output;
  EXPECT_EQ(runSimulate("--help", directory, &output), 0);
  EXPECT_NE(output.find("constant-angular-linear-velocity"), std::string::npos);
}

TEST(SimulateCliTest, SameSeedGivesByteIdenticalFiles) {
  const TestDirectory directory;
  const std::string common = " --motion planar --duration 3 --time-offset -0.02 --seed 5 -o ";
  ASSERT_EQ(runSimulate(common + directory.file("a"), directory), 0);
  ASSERT_EQ(runSimulate(common + directory.file("b"), directory), 0);
  ASSERT_EQ(runSimulate(" --motion planar --duration 3 --time-offset -0.02 --seed 6 -o " + directory.file("c"),
                        directory),
            0);
  for (const char* name : {"local_poses.tum", "global_poses.tum", "imu0.csv", "truth.yaml"}) {
    const std::string a = readFile(directory.file(std::string("a/") + name));
    EXPECT_FALSE(a.empty()) << name;
    EXPECT_EQ(a, readFile(directory.file(std::string("b/") + name))) << name;
    EXPECT_NE(a, readFile(directory.file(std::string("c/") + name))) << name;
  }
  // The bag exists exactly when the build has ROS; when it does, it is reproducible too.
  const std::string bag_a = readFile(directory.file("a/simulation.bag"));
  EXPECT_EQ(bag_a, readFile(directory.file("b/simulation.bag")));
}

TEST(SimulateCliTest, SelectedOutputsOnly) {
  const TestDirectory directory;
  ASSERT_EQ(runSimulate("--write-truth --duration 1 -o " + directory.file("t"), directory), 0);
  EXPECT_TRUE(std::filesystem::exists(directory.file("t/truth.yaml")));
  EXPECT_FALSE(std::filesystem::exists(directory.file("t/local_poses.tum")));
  EXPECT_FALSE(std::filesystem::exists(directory.file("t/imu0.csv")));
  EXPECT_FALSE(std::filesystem::exists(directory.file("t/simulation.bag")));
}

TEST(SimulateCliTest, ImuCsvHoldsTheSimulatedSamples) {
  const TestDirectory directory;
  const std::string arguments =
      "--motion general --duration 2 --seed 9 --imu-rate 400 --imu-gyro-bias '0.01 -0.02 0.003' "
      "--imu-accel-bias '0.1 0 -0.05' --write-tum";
  ASSERT_EQ(runSimulate(arguments + " -o " + directory.file("out"), directory), 0);
  // The same arguments through the tool's own option parsing, in this process: its scenario.
  CLI::App app;
  obscal::simulation::SimulateArguments parsed;
  obscal::simulation::defineOptions(app, parsed);
  app.parse(arguments);
  const obscal::simulation::SimulatedData data =
      obscal::simulation::simulate(obscal::simulation::toCommand(parsed, false).scenario);
  const auto read = obscal::io::readImuFile(directory.file("out/imu0.csv"));
  ASSERT_EQ(read.size(), data.imu.size());
  EXPECT_EQ(read.size(), 801U);  // 2 s at 400 Hz, both ends
  for (std::size_t k = 0; k < read.size(); ++k) {
    EXPECT_EQ(read[k].t_ns, data.imu[k].t_ns) << k;
    EXPECT_EQ(read[k].gyro, data.imu[k].gyro_b) << k;
    EXPECT_EQ(read[k].accel, data.imu[k].accel_b) << k;
  }
  // The options reached the scenario compared against (the bias is in every sample).
  EXPECT_EQ(data.imu.front().gyro_bias_b, Eigen::Vector3d(0.01, -0.02, 0.003));
  EXPECT_EQ(data.imu.front().accel_bias_b, Eigen::Vector3d(0.1, 0, -0.05));
}

TEST(SimulateCliTest, CameraImuBadUsageExitsTwoNamingTheOption) {
  const TestDirectory directory;
  const std::string folder = " --write-folder " + directory.file("rec");
  struct Case {
    std::string arguments;
    std::string option;
  };
  for (const Case& c : {Case{"--camera-imu", "--camera-imu"}, Case{"--camera-imu --target circles" + folder, "--target"},
                        Case{"--camera-imu --image-size 700x480" + folder, "--image-size"},
                        Case{"--camera-imu --camera-motion spin" + folder, "--camera-motion"},
                        Case{"--camera-imu --exposure -1" + folder, "--exposure"}, Case{folder, "--write-folder"}}) {
    std::string output;
    EXPECT_EQ(runSimulate(c.arguments, directory, &output), 2) << c.arguments;
    EXPECT_NE(output.find(c.option), std::string::npos) << c.arguments << " printed: " << output;
    EXPECT_FALSE(std::filesystem::exists(directory.file("rec"))) << c.arguments;
  }
}

// The folder the tool writes is the recording of its parsed options: same frames, same pixels.
TEST(SimulateCliTest, CameraImuFolderHoldsTheParsedRecording) {
  const TestDirectory directory;
  const std::string arguments =
      "--camera-imu --duration 0.4 --seed 3 --image-size 188x120 --supersampling 1 --target checkerboard "
      "--camera-motion target-wave-one-axis --time-offset 0.01";
  ASSERT_EQ(runSimulate(arguments + " --write-folder " + directory.file("rec"), directory), 0);
  CLI::App app;
  obscal::simulation::SimulateArguments parsed;
  obscal::simulation::defineOptions(app, parsed);
  app.parse(arguments + " --write-folder unused");
  const obscal::simulation::SimulateCommand command = obscal::simulation::toCommand(parsed, false);
  ASSERT_TRUE(command.camera_imu.has_value());
  const obscal::simulation::CameraImuOptions& options = command.camera_imu->options;
  EXPECT_TRUE(options.motion.one_axis);
  EXPECT_EQ(options.target.kind(), obscal::TargetKind::kCheckerboard);
  EXPECT_EQ(options.extrinsic.tau_bc_s, 0.01);
  // Without --extrinsic: EuRoC cam0's T_imu_cam, not the odometry default.
  EXPECT_EQ(options.extrinsic.T_bc.matrix(), obscal::simulation::eurocCam0ImuFromCamera().matrix());
  const obscal::simulation::CameraImuRecording recording = obscal::simulation::simulateCameraImu(options);
  obscal::io::ImageFolderSource source(directory.file("rec"));
  ASSERT_EQ(source.frameCount(), recording.frameCount());
  ASSERT_EQ(recording.frameCount(), 8U);
  for (std::size_t i = 0; i < recording.frameCount(); ++i) {
    const auto frame = source.next();
    ASSERT_TRUE(frame.has_value());
    EXPECT_EQ(frame->image.cols, 188);
    EXPECT_EQ(cv::norm(frame->image, recording.frame(i).rendered.image, cv::NORM_INF), 0.0) << i;
  }
  EXPECT_NE(readFile(directory.file("rec/truth.yaml")).find("target-wave-one-axis"), std::string::npos);
}

}  // namespace
