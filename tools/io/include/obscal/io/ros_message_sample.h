// The one type dispatch from a ROS 1 message of a pose or position topic to an obscal sample (and
// the conversion of an IMU message, imuReadingOf), for
// the bag reader (rosbag::MessageInstance, bag_reader.cpp) and the ROS node
// (topic_tools::ShapeShifter, tools/ros): a message means the same in a bag and on a live topic.
// tf2_msgs/TFMessage topics carry frame pairs rather than one sample a message: TfChainSampler
// (tf_chain_sampler.h) turns them into poses.
//
// Types: poses from nav_msgs/Odometry (with pose covariance and body twist),
// geometry_msgs/PoseStamped, geometry_msgs/PoseWithCovarianceStamped (with pose covariance),
// geometry_msgs/TransformStamped; positions from sensor_msgs/NavSatFix (east-north-up, with
// position covariance unless its type is unknown; NavSatFixToEnu) and geometry_msgs/PointStamped.
// Values are checked and converted as ros_message_conversion.h says; a message that fails is
// kInvalid with the reason, a NavSatFix without a fix is kNoFix.
// ROS adapter: header-only (each includer uses its own ROS include directories).
#pragma once

#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <geometry_msgs/PointStamped.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <ros/time.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/NavSatFix.h>

#include "obscal/core/body_twist.h"
#include "obscal/core/errors.h"
#include "obscal/core/se3.h"
#include "obscal/io/imu_files.h"
#include "obscal/io/ros_message_as.h"
#include "obscal/io/ros_message_conversion.h"

namespace obscal::io {

constexpr const char* kTfMessageType = "tf2_msgs/TFMessage";

// The pose topic types, TFMessage included, and the position topic types, in the order messages list them.
inline const std::vector<std::string>& poseMessageTypes() {
  static const std::vector<std::string> types = {"nav_msgs/Odometry", "geometry_msgs/PoseStamped",
                                                 "geometry_msgs/PoseWithCovarianceStamped",
                                                 "geometry_msgs/TransformStamped", kTfMessageType};
  return types;
}
inline const std::vector<std::string>& positionMessageTypes() {
  static const std::vector<std::string> types = {"sensor_msgs/NavSatFix", "geometry_msgs/PointStamped"};
  return types;
}
inline bool isPositionMessageType(const std::string& type) {
  const std::vector<std::string>& p = positionMessageTypes();
  return std::find(p.begin(), p.end(), type) != p.end();
}
// "a, b, c", for the messages that list supported types.
inline std::string typeList(const std::vector<std::string>& types) {
  std::string out;
  for (const std::string& t : types) out += (out.empty() ? "" : ", ") + t;
  return out;
}

struct RosSample {
  enum class Kind { kPose, kPosition, kInvalid, kNoFix };
  Kind kind = Kind::kInvalid;
  ros::Time header_stamp;
  SE3 T;                                             // kPose
  std::optional<Eigen::Matrix<double, 6, 6>> pose_covariance;  // (rotation, position)
  std::optional<BodyTwist> twist;                    // nav_msgs/Odometry with a finite twist
  Eigen::Vector3d r = Eigen::Vector3d::Zero();       // kPosition
  std::optional<Eigen::Matrix3d> position_covariance;
  std::string why;                                   // kInvalid: the reason
};

namespace detail {

inline RosSample poseSample(const ros::Time& stamp, const std::optional<SE3>& T, const std::string& why) {
  RosSample s;
  s.header_stamp = stamp;
  if (T) {
    s.kind = RosSample::Kind::kPose;
    s.T = *T;
  } else {
    s.why = why;
  }
  return s;
}

inline RosSample invalidSample(const std::string& why) {
  RosSample s;
  s.why = why;
  return s;
}

}  // namespace detail

// `message`: anything with getDataType() and instantiate<M>() (rosbag::MessageInstance,
// topic_tools::ShapeShifter) of a type above other than TFMessage (InvalidArgument otherwise:
// callers check a topic's type first); a message of another definition of its type is kInvalid
// (messageAs). `enu` converts the NavSatFix fixes of one stream.
template <typename Message>
RosSample sampleOf(const Message& message, NavSatFixToEnu& enu) {
  const std::string type = message.getDataType();
  std::string why;
  if (type == "nav_msgs/Odometry") {
    const auto m = messageAs<nav_msgs::Odometry>(message);
    if (!m) return detail::invalidSample(otherDefinition(type));
    RosSample s = detail::poseSample(m->header.stamp, poseFromRos(m->pose.pose, why), why);
    s.pose_covariance = poseCovarianceFromRos(m->pose.covariance);
    const auto& tw = m->twist.twist;
    BodyTwist twist;
    twist.omega_ba_b = Eigen::Vector3d(tw.angular.x, tw.angular.y, tw.angular.z);
    twist.v_ba_b = Eigen::Vector3d(tw.linear.x, tw.linear.y, tw.linear.z);
    if (twist.omega_ba_b.allFinite() && twist.v_ba_b.allFinite()) s.twist = twist;
    return s;
  }
  if (type == "geometry_msgs/PoseStamped") {
    const auto m = messageAs<geometry_msgs::PoseStamped>(message);
    if (!m) return detail::invalidSample(otherDefinition(type));
    return detail::poseSample(m->header.stamp, poseFromRos(m->pose, why), why);
  }
  if (type == "geometry_msgs/PoseWithCovarianceStamped") {
    const auto m = messageAs<geometry_msgs::PoseWithCovarianceStamped>(message);
    if (!m) return detail::invalidSample(otherDefinition(type));
    RosSample s = detail::poseSample(m->header.stamp, poseFromRos(m->pose.pose, why), why);
    s.pose_covariance = poseCovarianceFromRos(m->pose.covariance);
    return s;
  }
  if (type == "geometry_msgs/TransformStamped") {
    const auto m = messageAs<geometry_msgs::TransformStamped>(message);
    if (!m) return detail::invalidSample(otherDefinition(type));
    return detail::poseSample(m->header.stamp, poseFromRos(m->transform, why), why);
  }
  RosSample s;
  if (type == "sensor_msgs/NavSatFix") {
    const auto m = messageAs<sensor_msgs::NavSatFix>(message);
    if (!m) return detail::invalidSample(otherDefinition(type));
    s.header_stamp = m->header.stamp;
    switch (enu.convert(*m, s.r, s.position_covariance)) {
      case NavSatFixToEnu::Outcome::kConverted:
        s.kind = RosSample::Kind::kPosition;
        break;
      case NavSatFixToEnu::Outcome::kNoFix:
        s.kind = RosSample::Kind::kNoFix;
        break;
      case NavSatFixToEnu::Outcome::kInvalid:
        s.why = "latitude/longitude/altitude invalid";
        break;
    }
    return s;
  }
  if (type == "geometry_msgs/PointStamped") {
    const auto m = messageAs<geometry_msgs::PointStamped>(message);
    if (!m) return detail::invalidSample(otherDefinition(type));
    s.header_stamp = m->header.stamp;
    s.r = Eigen::Vector3d(m->point.x, m->point.y, m->point.z);
    if (s.r.allFinite()) {
      s.kind = RosSample::Kind::kPosition;
    } else {
      s.why = "point is not finite";
    }
    return s;
  }
  throw InvalidArgument("sampleOf: " + type + " is not a pose or position message type");
}

// sensor_msgs/Imu as a reading stamped t_ns (the header stamp or the record/receipt time, the
// caller's choice): angular_velocity and linear_acceleration as they are (the caller rejects
// non-finite values); orientation and covariances are not read.
inline ImuReading imuReadingOf(const sensor_msgs::Imu& m, Timestamp t_ns) {
  ImuReading r;
  r.t_ns = t_ns;
  r.gyro = Eigen::Vector3d(m.angular_velocity.x, m.angular_velocity.y, m.angular_velocity.z);
  r.accel = Eigen::Vector3d(m.linear_acceleration.x, m.linear_acceleration.y, m.linear_acceleration.z);
  return r;
}

}  // namespace obscal::io
