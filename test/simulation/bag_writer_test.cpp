// The ROS 1 bag holds every stream with the right topics, types, counts and content.
#include <GeographicLib/LocalCartesian.hpp>
#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/NavSatFix.h>

#include <map>
#include <string>

#include <gtest/gtest.h>

#include "obscal/core/errors.h"
#include "obscal/simulation/bag_writer.h"
#include "test_directory.h"

namespace obscal {
namespace simulation {
namespace {

Scenario testScenario() {
  Scenario scenario;
  scenario.motion.duration_s = 2.0;
  scenario.extrinsic = {SE3(SO3::Exp(Eigen::Vector3d(0.0, 0.0, 0.5)), Eigen::Vector3d(0.3, 0.1, -0.2)), 0.01};
  scenario.global_position.noise_m = Eigen::Vector3d(0.02, 0.03, 0.05);
  scenario.imu.noise.gyroscope_noise_density = 1e-4;
  return scenario;
}

TEST(BagWriterTest, TopicsTypesCountsAndContent) {
  const TestDirectory directory;
  const Scenario scenario = testScenario();
  const SimulatedData data = simulate(scenario);
  writeBag(directory.file("sim.bag"), scenario, data);

  rosbag::Bag bag(directory.file("sim.bag"), rosbag::bagmode::Read);
  rosbag::View view(bag);
  std::map<std::string, std::string> types;
  std::map<std::string, std::size_t> counts;
  for (const rosbag::ConnectionInfo* connection : view.getConnections()) {
    types[connection->topic] = connection->datatype;
  }
  for (const rosbag::MessageInstance& m : view) ++counts[m.getTopic()];
  EXPECT_EQ(types["/odom"], "nav_msgs/Odometry");
  EXPECT_EQ(types["/global/pose"], "geometry_msgs/PoseStamped");
  EXPECT_EQ(types["/gps/fix"], "sensor_msgs/NavSatFix");
  EXPECT_EQ(types["/imu"], "sensor_msgs/Imu");
  EXPECT_EQ(counts["/odom"], data.local_poses.size());
  EXPECT_EQ(counts["/global/pose"], data.global_poses.size());
  EXPECT_EQ(counts["/gps/fix"], data.global_positions.size());
  EXPECT_EQ(counts["/imu"], data.imu.size());

  rosbag::View odometry(bag, rosbag::TopicQuery("/odom"));
  const nav_msgs::Odometry::ConstPtr odom = odometry.begin()->instantiate<nav_msgs::Odometry>();
  ASSERT_TRUE(odom);
  EXPECT_EQ(static_cast<Timestamp>(odom->header.stamp.toNSec()), data.local_poses.front().t_ns);
  EXPECT_EQ(odom->pose.pose.position.x, data.local_poses.front().T_ab.translation().x());
  EXPECT_EQ(odom->child_frame_id, "base_link");

  rosbag::View fixes(bag, rosbag::TopicQuery("/gps/fix"));
  const sensor_msgs::NavSatFix::ConstPtr fix = fixes.begin()->instantiate<sensor_msgs::NavSatFix>();
  ASSERT_TRUE(fix);
  EXPECT_EQ(fix->status.status, sensor_msgs::NavSatStatus::STATUS_FIX);
  EXPECT_EQ(fix->position_covariance_type, sensor_msgs::NavSatFix::COVARIANCE_TYPE_DIAGONAL_KNOWN);
  EXPECT_DOUBLE_EQ(fix->position_covariance[8], 0.05 * 0.05);
  // Back to ENU through an independent forward conversion.
  const GeographicLib::LocalCartesian enu(scenario.origin.latitude_deg, scenario.origin.longitude_deg,
                                          scenario.origin.altitude_m);
  Eigen::Vector3d r_ca_a;
  enu.Forward(fix->latitude, fix->longitude, fix->altitude, r_ca_a.x(), r_ca_a.y(), r_ca_a.z());
  EXPECT_LT((r_ca_a - data.global_positions.front().r_ca_a).norm(), 1e-6);

  rosbag::View imus(bag, rosbag::TopicQuery("/imu"));
  const sensor_msgs::Imu::ConstPtr imu = imus.begin()->instantiate<sensor_msgs::Imu>();
  ASSERT_TRUE(imu);
  EXPECT_EQ(imu->angular_velocity.z, data.imu.front().gyro_b.z());
  EXPECT_EQ(imu->linear_acceleration.x, data.imu.front().accel_b.x());
  EXPECT_EQ(imu->orientation_covariance[0], -1.0);
}

TEST(BagWriterTest, NonPositiveStampIsRejectedAndNoFileIsLeft) {
  const TestDirectory directory;
  Scenario scenario = testScenario();
  scenario.motion.start_time_ns = 0;  // the first sample would be at ROS time 0
  EXPECT_THROW(writeBag(directory.file("sim.bag"), scenario, simulate(scenario)), InvalidArgument);
  EXPECT_TRUE(std::filesystem::is_empty(directory.path()));
}

}  // namespace
}  // namespace simulation
}  // namespace obscal
