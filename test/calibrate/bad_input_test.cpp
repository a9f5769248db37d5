// Bad input makes obscal_calibrate exit with code 2 and a message naming the file, topic, line or
// field at fault, and leaves nothing on disk; recoverable defects (a few duplicate or late stamps, a
// gap in the local stream) are handled and counted in the result.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "extra_topics_bag.h"
#include "process_directory.h"
#include "result_file.h"
#include "simulated_data_set.h"
#include "tool_run.h"

namespace obscal::test {
namespace {

std::vector<std::string> linesOf(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string writeLines(const std::string& name, const std::vector<std::string>& lines) {
  const std::string path = processDirectory() + name;
  std::ofstream out(path);
  for (const std::string& line : lines) out << line << "\n";
  return path;
}

// Runs with a result and a launch file requested; expects exit 2, every fragment in the message,
// and neither output on disk.
void expectRejected(const std::string& arguments, const std::vector<std::string>& fragments) {
  const std::string output = processDirectory() + "rejected.yaml";
  const std::string launch = processDirectory() + "rejected.launch";
  const ToolRun run = runCalibrate(arguments + " -q -o " + output + " --launch " + launch);
  EXPECT_EQ(run.exit_code, 2) << run.out;
  for (const std::string& fragment : fragments) EXPECT_NE(run.out.find(fragment), std::string::npos) << run.out;
  EXPECT_FALSE(exists(output)) << "a result was written after a failure";
  EXPECT_FALSE(exists(launch)) << "a launch file was written after a failure";
}

std::string globalTum() { return " --global " + generalMotionDataSet().global_tum; }

TEST(BadInputTest, MissingAndUnreadableFilesAreNamed) {
  expectRejected("--local /nonexistent/local.tum" + globalTum(), {"/nonexistent/local.tum"});
  // A directory stands in for an unreadable file: the tests may run as root, who reads any file.
  const std::string directory = processDirectory() + "a_directory.tum";
  std::filesystem::create_directories(directory);
  expectRejected("--local " + directory + globalTum(), {directory});
}

TEST(BadInputTest, FilesThatAreNotBagsAndTruncatedBagsAreNamed) {
  const std::string not_a_bag = writeLines("not_a.bag", {"1 0 0 0 0 0 0 1"});
  expectRejected("--bag " + not_a_bag + " --local-topic /odom --global-topic /global/pose",
                 {not_a_bag, "cannot open as a ROS 1 bag"});

  const std::string truncated = processDirectory() + "truncated.bag";
  std::filesystem::copy_file(generalMotionDataSet().bag, truncated, std::filesystem::copy_options::overwrite_existing);
  std::filesystem::resize_file(truncated, std::filesystem::file_size(truncated) / 2);
  expectRejected("--bag " + truncated + " --local-topic /odom --global-topic /global/pose", {truncated});
}

TEST(BadInputTest, AbsentTopicListsTheTopicsAndTheirTypes) {
  const std::string bag = generalMotionDataSet().bag;
  expectRejected("--bag " + bag + " --local-topic /no/such/odom --global-topic /global/pose",
                 {"/no/such/odom", "/odom (nav_msgs/Odometry", "/gps/fix (sensor_msgs/NavSatFix",
                  "/global/pose (geometry_msgs/PoseStamped"});
}

TEST(BadInputTest, UnsupportedTopicTypeIsNamed) {
  expectRejected("--bag " + generalMotionDataSet().bag + " --local-topic /imu --global-topic /global/pose",
                 {"/imu", "sensor_msgs/Imu", "not a supported pose type"});
}

// A GPS topic that never had a fix is present but holds no usable message.
TEST(BadInputTest, TopicWithoutUsableMessagesIsNamed) {
  const SimulatedDataSet& d = generalMotionDataSet();
  const std::string bag = processDirectory() + "no_fix.bag";
  std::filesystem::copy_file(d.bag, bag, std::filesystem::copy_options::overwrite_existing);
  appendNoFixTopic(bag, "/gps/no_fix", d.data.global_positions);
  expectRejected("--bag " + bag + " --local-topic /odom --global-topic /gps/no_fix",
                 {"/gps/no_fix", "all " + std::to_string(d.data.global_positions.size()) + " fixes lack a valid status"});
}

TEST(BadInputTest, StreamsThatDoNotOverlapPrintBothSpans) {
  std::vector<std::string> lines = linesOf(generalMotionDataSet().global_tum);
  // 100 s later: beyond the default time-offset search of +-5 s.
  for (std::string& line : lines) line.replace(0, line.find(' '), std::to_string(std::stod(line.substr(0, line.find(' '))) + 100.0));
  const std::string late = writeLines("late_global.tum", lines);
  expectRejected("--local " + generalMotionDataSet().local_tum + " --global " + late,
                 {"do not overlap", "local spans [1700000000.000, 1700000030.000] s",
                  "global spans [1700000100.0", "--wide-time-offset-search"});
}

TEST(BadInputTest, NanAndNonUnitQuaternionsNameTheLine) {
  std::vector<std::string> lines = linesOf(generalMotionDataSet().local_tum);
  std::vector<std::string> with_nan = lines;
  with_nan[4] = with_nan[4].substr(0, with_nan[4].rfind(' ')) + " nan";
  const std::string nan_file = writeLines("nan_quaternion.tum", with_nan);
  expectRejected("--local " + nan_file + globalTum(), {nan_file + ":5:"});

  std::vector<std::string> non_unit = lines;
  non_unit[6] = non_unit[6].substr(0, non_unit[6].rfind(' ')) + " 2.0";
  const std::string non_unit_file = writeLines("non_unit_quaternion.tum", non_unit);
  expectRejected("--local " + non_unit_file + globalTum(), {non_unit_file + ":7:", "quaternion"});
}

TEST(BadInputTest, FewDuplicateAndLateStampsAreSortedAndCounted) {
  const SimulatedDataSet& d = generalMotionDataSet();
  std::vector<std::string> lines = linesOf(d.local_tum);
  const std::size_t samples = lines.size();
  for (std::size_t k : {100u, 900u, 2000u}) lines.insert(lines.begin() + static_cast<long>(k), lines[k]);
  for (std::size_t k : {500u, 1500u}) std::swap(lines[k], lines[k + 1]);
  const std::string output = processDirectory() + "disordered.json";
  const ToolRun run =
      runCalibrate("--local " + writeLines("disordered.tum", lines) + globalTum() + " --json -q -o " + output);
  ASSERT_EQ(run.exit_code, 0) << run.out;
  const nlohmann::json local = readJson(output).at("input").at("local");
  EXPECT_EQ(local.at("rejected").at("duplicate_stamps").get<int>(), 3);
  EXPECT_EQ(local.at("reordered").get<int>(), 2);
  EXPECT_EQ(local.at("used").get<std::size_t>(), samples);
}

TEST(BadInputTest, ManyLateStampsAreAnError) {
  std::vector<std::string> lines = linesOf(generalMotionDataSet().local_tum);
  // Every 3rd pair swapped: 33 % of the samples late, above the readers' 25 % limit (more likely
  // a wrong column than late samples).
  for (std::size_t k = 0; k + 1 < lines.size(); k += 3) std::swap(lines[k], lines[k + 1]);
  const std::string file = writeLines("shuffled.tum", lines);
  expectRejected("--local " + file + globalTum(), {file, "out of time order"});
}

// Two seconds of odometry missing: the global samples whose body time falls in the gap are rejected
// and counted, never matched against odometry interpolated across the gap.
TEST(BadInputTest, GapInTheLocalStreamIsCountedInTheResult) {
  const SimulatedDataSet& d = generalMotionDataSet();
  const Timestamp gap_begin = d.data.local_poses.front().t_ns + fromSeconds(12.0);
  const Timestamp gap_end = gap_begin + fromSeconds(2.0);
  std::vector<std::string> lines = linesOf(d.local_tum);
  std::vector<std::string> kept;
  for (std::size_t k = 0; k < lines.size(); ++k) {
    const Timestamp t = d.data.local_poses[k].t_ns;
    if (t <= gap_begin || t >= gap_end) kept.push_back(lines[k]);
  }
  std::size_t in_gap = 0;
  for (const auto& g : d.data.global_poses) {
    const Timestamp t_body = g.t_c_ns + fromSeconds(d.scenario.extrinsic.tau_bc_s);
    in_gap += t_body > gap_begin && t_body < gap_end ? 1 : 0;
  }
  const std::string output = processDirectory() + "gap.json";
  const ToolRun run = runCalibrate("--local " + writeLines("gap.tum", kept) + globalTum() + " --json -q -o " + output);
  ASSERT_TRUE(run.exit_code == 0 || run.exit_code == 3) << run.out;
  const nlohmann::json counts = readJson(output).at("calibrator_counts");
  // The calibrator places a sample at t_c + its own tau estimate, which may move one sample across
  // an edge of the gap.
  EXPECT_NEAR(counts.at("rejected_in_local_gap").get<double>(), static_cast<double>(in_gap), 1.0);
  // Every global sample the calibrator accepted became a keyframe or was rejected for its stamp.
  EXPECT_EQ(counts.at("global_accepted").get<std::size_t>(), d.data.global_poses.size());
  EXPECT_EQ(counts.at("keyframes").get<std::size_t>() + counts.at("rejected_in_local_gap").get<std::size_t>() +
                counts.at("rejected_outside_local_span").get<std::size_t>(),
            d.data.global_poses.size());
}

}  // namespace
}  // namespace obscal::test
