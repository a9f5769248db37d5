// obscal_simulate, run as a process: bad usage exits 2 naming the option, --help exits 0, and
// the same seed gives byte-identical files.
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/wait.h>

#include <gtest/gtest.h>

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
  for (const char* name : {"local_poses.tum", "global_poses.tum", "truth.yaml"}) {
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
  EXPECT_FALSE(std::filesystem::exists(directory.file("t/simulation.bag")));
}

}  // namespace
