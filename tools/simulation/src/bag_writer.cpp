#include "obscal/simulation/bag_writer.h"

#include <GeographicLib/LocalCartesian.hpp>
#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/NavSatFix.h>

#include <cmath>

#include "obscal/core/errors.h"
#include "obscal/io/atomic_file.h"
#include "obscal/io/ros_message_conversion.h"
#include "ros_imu_message.h"

namespace obscal {
namespace simulation {
namespace {

using detail::setDiagonal3;
using detail::vectorMessage;

void writeLocalPoses(rosbag::Bag& bag, const Scenario& scenario, const SimulatedData& data, const BagTopics& topics) {
  const PoseNoise& noise = scenario.local_pose.noise;
  for (const StampedPose& sample : data.local_poses) {
    const KinematicState truth = data.motion.stateAt(sample.t_ns);
    nav_msgs::Odometry msg;
    msg.header.stamp = io::rosTime(sample.t_ns);
    msg.header.frame_id = topics.world_frame;
    msg.child_frame_id = topics.body_frame;
    msg.pose.pose = io::poseToRos(sample.T_ab);
    // ROS orders the 6x6 covariance (x, y, z, rot x, rot y, rot z).
    for (int i = 0; i < 3; ++i) {
      msg.pose.covariance[static_cast<std::size_t>(7 * i)] = noise.position_m[i] * noise.position_m[i];
      msg.pose.covariance[static_cast<std::size_t>(7 * (i + 3))] = noise.rotation_rad[i] * noise.rotation_rad[i];
    }
    msg.twist.twist.linear = vectorMessage(truth.v_ba_b());
    msg.twist.twist.angular = vectorMessage(truth.omega_ba_b);
    bag.write(topics.local_pose_topic, msg.header.stamp, msg);
  }
}

void writeGlobalPoses(rosbag::Bag& bag, const SimulatedData& data, const BagTopics& topics) {
  for (const GlobalPoseSample& sample : data.global_poses) {
    geometry_msgs::PoseStamped msg;
    msg.header.stamp = io::rosTime(sample.t_c_ns);
    msg.header.frame_id = topics.world_frame;
    msg.pose = io::poseToRos(sample.T_ac);
    bag.write(topics.global_pose_topic, msg.header.stamp, msg);
  }
}

void writeGlobalPositions(rosbag::Bag& bag, const Scenario& scenario, const SimulatedData& data,
                          const BagTopics& topics) {
  const GeodeticOrigin& origin = scenario.origin;
  if (!std::isfinite(origin.latitude_deg) || std::abs(origin.latitude_deg) > 90.0 ||
      !std::isfinite(origin.longitude_deg) || std::abs(origin.longitude_deg) > 180.0 ||
      !std::isfinite(origin.altitude_m)) {
    throw InvalidArgument("GeodeticOrigin must have latitude in [-90, 90], longitude in [-180, 180], finite altitude");
  }
  // Frame a is the local ENU frame at the origin, as GeographicLib's LocalCartesian defines it.
  const GeographicLib::LocalCartesian enu(origin.latitude_deg, origin.longitude_deg, origin.altitude_m);
  for (const GlobalPositionSample& sample : data.global_positions) {
    sensor_msgs::NavSatFix msg;
    msg.header.stamp = io::rosTime(sample.t_c_ns);
    msg.header.frame_id = topics.sensor_frame;
    msg.status.status = sensor_msgs::NavSatStatus::STATUS_FIX;
    msg.status.service = sensor_msgs::NavSatStatus::SERVICE_GPS;
    enu.Reverse(sample.r_ca_a.x(), sample.r_ca_a.y(), sample.r_ca_a.z(), msg.latitude, msg.longitude, msg.altitude);
    setDiagonal3(msg.position_covariance, scenario.global_position.noise_m);
    msg.position_covariance_type = sensor_msgs::NavSatFix::COVARIANCE_TYPE_DIAGONAL_KNOWN;
    bag.write(topics.global_position_topic, msg.header.stamp, msg);
  }
}

void writeImu(rosbag::Bag& bag, const Scenario& scenario, const SimulatedData& data, const BagTopics& topics) {
  for (const ImuSample& sample : data.imu) {
    const sensor_msgs::Imu msg = detail::imuMessage(sample, scenario.imu, topics.body_frame);
    bag.write(topics.imu_topic, msg.header.stamp, msg);
  }
}

}  // namespace

void writeBag(const std::string& path, const Scenario& scenario, const SimulatedData& data, const BagTopics& topics) {
  io::writeFileAtomically(path, [&](const std::string& temporary) {
    rosbag::Bag bag;
    try {
      bag.open(temporary, rosbag::bagmode::Write);
      if (!topics.local_pose_topic.empty()) writeLocalPoses(bag, scenario, data, topics);
      if (!topics.global_pose_topic.empty()) writeGlobalPoses(bag, data, topics);
      if (!topics.global_position_topic.empty()) writeGlobalPositions(bag, scenario, data, topics);
      if (!topics.imu_topic.empty()) writeImu(bag, scenario, data, topics);
      bag.close();
    } catch (const rosbag::BagException& e) {
      throw Error("cannot write bag '" + path + "': " + e.what());
    }
  });
}

}  // namespace simulation
}  // namespace obscal
