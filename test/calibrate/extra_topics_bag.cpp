#include "extra_topics_bag.h"

#include <geometry_msgs/PointStamped.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <rosbag/bag.h>
#include <sensor_msgs/NavSatFix.h>
#include <tf2_msgs/TFMessage.h>

#include "obscal/core/errors.h"
#include "obscal/io/ros_message_conversion.h"

namespace obscal::test {
namespace {

geometry_msgs::TransformStamped transformMessage(const StampedPose& p, const std::string& parent,
                                                 const std::string& child) {
  geometry_msgs::TransformStamped msg;
  msg.header.stamp = io::rosTime(p.t_ns);
  msg.header.frame_id = parent;
  msg.child_frame_id = child;
  msg.transform = io::transformToRos(p.T_ab);
  return msg;
}

void openOrThrow(rosbag::Bag& bag, const std::string& path, rosbag::bagmode::BagMode mode) {
  try {
    bag.open(path, mode);
  } catch (const rosbag::BagException& e) {
    throw Error("cannot open bag '" + path + "': " + e.what());
  }
}

}  // namespace

void appendExtraTopics(const std::string& bag_path, const std::vector<StampedPose>& local,
                       const std::vector<simulation::GlobalPositionSample>& positions, const ExtraTopics& topics) {
  rosbag::Bag bag;
  openOrThrow(bag, bag_path, rosbag::bagmode::Append);
  for (const StampedPose& p : local) {
    geometry_msgs::PoseStamped pose;
    pose.header.stamp = io::rosTime(p.t_ns);
    pose.header.frame_id = topics.tf_parent;
    pose.pose = io::poseToRos(p.T_ab);
    bag.write(topics.pose_stamped, pose.header.stamp, pose);

    geometry_msgs::PoseWithCovarianceStamped with_covariance;
    with_covariance.header = pose.header;
    with_covariance.pose.pose = pose.pose;
    for (std::size_t i = 0; i < 6; ++i) with_covariance.pose.covariance[7 * i] = 1e-6;
    bag.write(topics.pose_with_covariance, pose.header.stamp, with_covariance);

    const geometry_msgs::TransformStamped transform = transformMessage(p, topics.tf_parent, topics.tf_child);
    bag.write(topics.transform_stamped, pose.header.stamp, transform);
    tf2_msgs::TFMessage tf;
    tf.transforms.push_back(transform);
    bag.write(topics.tf, pose.header.stamp, tf);
  }
  for (const simulation::GlobalPositionSample& p : positions) {
    geometry_msgs::PointStamped point;
    point.header.stamp = io::rosTime(p.t_c_ns);
    point.header.frame_id = "world";
    point.point.x = p.r_ca_a.x();
    point.point.y = p.r_ca_a.y();
    point.point.z = p.r_ca_a.z();
    bag.write(topics.point_stamped, point.header.stamp, point);
  }
  bag.close();
}

void appendNoFixTopic(const std::string& bag_path, const std::string& topic,
                      const std::vector<simulation::GlobalPositionSample>& positions) {
  rosbag::Bag bag;
  openOrThrow(bag, bag_path, rosbag::bagmode::Append);
  for (const simulation::GlobalPositionSample& p : positions) {
    sensor_msgs::NavSatFix fix;
    fix.header.stamp = io::rosTime(p.t_c_ns);
    fix.header.frame_id = "gps";
    fix.status.status = sensor_msgs::NavSatStatus::STATUS_NO_FIX;
    fix.position_covariance_type = sensor_msgs::NavSatFix::COVARIANCE_TYPE_UNKNOWN;
    bag.write(topic, fix.header.stamp, fix);
  }
  bag.close();
}

}  // namespace obscal::test
