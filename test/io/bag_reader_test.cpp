// The rosbag reader on bags recorded by others (../shared/data) and on damaged copies.
#include "obscal/io/bag_reader.h"

#include <cstdio>
#include <fstream>
#include <iterator>

#include <gtest/gtest.h>

#include "shared_data.h"
#include "unique_temp_path.h"

namespace obscal::io {
namespace {

const std::string kData = test::sharedDataDir();
const std::string kTfBag = kData + "/evo/tf_example.bag";
const std::string kJackalBag = kData + "/robot_localization/test2.bag";

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(BagReaderTest, ListsTopicsWithTypesAndCounts) {
  OBSCAL_REQUIRE_SHARED_FILE(kJackalBag);
  const auto topics = listBagTopics(kJackalBag);
  ASSERT_EQ(topics.size(), 2u);
  EXPECT_EQ(topics[0].name, "/imu/data");
  EXPECT_EQ(topics[0].type, "sensor_msgs/Imu");
  EXPECT_EQ(topics[0].messages, 3061u);
  EXPECT_EQ(topics[1].type, "nav_msgs/Odometry");
}

TEST(BagReaderTest, ReadsOdometryWithTwist) {
  OBSCAL_REQUIRE_SHARED_FILE(kJackalBag);
  ReadReport report;
  const auto poses = readBagPoses(kJackalBag, "/jackal_velocity_controller/odom", {}, &report);
  EXPECT_EQ(report.data_lines, 3060u);
  EXPECT_EQ(poses.size() + report.duplicate_stamps, 3060u);
  EXPECT_TRUE(poses.front().has_twist);
  EXPECT_NEAR(poses.front().pose.t_ns * 1e-9, 47.6, 0.1);
  // A ground robot: the pose stays near the plane z = 0.
  for (const BagPose& p : poses) EXPECT_LT(std::abs(p.pose.T_ab.translation().z()), 0.05);
}

TEST(BagReaderTest, ReadsImu) {
  OBSCAL_REQUIRE_SHARED_FILE(kJackalBag);
  const auto imu = readBagImu(kJackalBag, "/imu/data");
  EXPECT_GT(imu.size(), 3000u);
  EXPECT_NEAR(imu.front().accel.norm(), 9.8, 0.5);
}

TEST(BagReaderTest, ReadsTfPairAndChainsThroughStaticTransforms) {
  OBSCAL_REQUIRE_SHARED_FILE(kTfBag);
  BagReadOptions options;
  options.parent_frame = "odom";
  options.child_frame = "base_footprint";
  const auto direct = readBagPoses(kTfBag, "/tf", options);
  EXPECT_EQ(direct.size(), 517u);
  options.child_frame = "base_link";  // base_footprint -> base_link comes from /tf_static (identity)
  const auto chained = readBagPoses(kTfBag, "/tf", options);
  ASSERT_EQ(chained.size(), direct.size());
  EXPECT_TRUE(chained[100].pose.T_ab.isApprox(direct[100].pose.T_ab, 1e-9));
  options.child_frame = "no_such_frame";
  EXPECT_NE(messageOf([&] { readBagPoses(kTfBag, "/tf", options); }).find("no_such_frame"), std::string::npos);
}

TEST(BagReaderTest, NamesAbsentTopicAndListsThosePresent) {
  OBSCAL_REQUIRE_SHARED_FILE(kJackalBag);
  const std::string msg = messageOf([] { readBagPoses(kJackalBag, "/odom"); });
  EXPECT_NE(msg.find("'/odom' is not in the bag"), std::string::npos) << msg;
  EXPECT_NE(msg.find("/jackal_velocity_controller/odom (nav_msgs/Odometry, 3060 messages)"), std::string::npos) << msg;
}

TEST(BagReaderTest, RejectsUnsupportedTopicType) {
  OBSCAL_REQUIRE_SHARED_FILE(kJackalBag);
  const std::string msg = messageOf([] { readBagPoses(kJackalBag, "/imu/data"); });
  EXPECT_NE(msg.find("sensor_msgs/Imu, which is not a supported pose type"), std::string::npos) << msg;
}

TEST(BagReaderTest, RejectsFilesThatAreNotBagsAndTruncatedBags) {
  const std::string not_a_bag = test::uniqueTempPath("not_a_bag.bag");
  std::ofstream(not_a_bag) << "1 0 0 0 0 0 0 1\n";
  EXPECT_NE(messageOf([&] { listBagTopics(not_a_bag); }).find("cannot open as a ROS 1 bag"), std::string::npos);
  std::remove(not_a_bag.c_str());
  EXPECT_FALSE(messageOf([] { listBagTopics("/nonexistent.bag"); }).empty());

  OBSCAL_REQUIRE_SHARED_FILE(kJackalBag);  // for the truncated copy below
  std::ifstream in(kJackalBag, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string truncated = test::uniqueTempPath("truncated.bag");
  std::ofstream(truncated, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  const std::string msg = messageOf([&] { readBagPoses(truncated, "/jackal_velocity_controller/odom"); });
  EXPECT_FALSE(msg.empty()) << "a truncated bag must be reported";
  EXPECT_NE(msg.find(truncated), std::string::npos) << msg;
  std::remove(truncated.c_str());
}

}  // namespace
}  // namespace obscal::io
