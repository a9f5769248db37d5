#include "stream_converter.h"

#include <algorithm>

#include <geometry_msgs/PointStamped.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/NavSatFix.h>

#include "obscal/core/errors.h"

namespace obscal::ros_node {
namespace {

const std::vector<std::string> kPoseTypes = {"nav_msgs/Odometry", "geometry_msgs/PoseStamped",
                                             "geometry_msgs/PoseWithCovarianceStamped",
                                             "geometry_msgs/TransformStamped", "tf2_msgs/TFMessage"};
const std::vector<std::string> kGlobalTypes = {"nav_msgs/Odometry",        "geometry_msgs/PoseStamped",
                                               "geometry_msgs/PoseWithCovarianceStamped",
                                               "geometry_msgs/TransformStamped", "tf2_msgs/TFMessage",
                                               "sensor_msgs/NavSatFix",    "geometry_msgs/PointStamped"};

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

}  // namespace

const std::vector<std::string>& StreamConverter::supportedTypes(StreamRole role) {
  return role == StreamRole::kLocal ? kPoseTypes : kGlobalTypes;
}

StreamConverter::StreamConverter(StreamRole role, std::string topic, std::string parent_frame, std::string child_frame,
                                 bool use_receipt_time)
    : role_(role),
      topic_(std::move(topic)),
      parent_frame_(std::move(parent_frame)),
      child_frame_(std::move(child_frame)),
      use_receipt_time_(use_receipt_time) {}

bool StreamConverter::isPositionStream() const {
  return type_ == "sensor_msgs/NavSatFix" || type_ == "geometry_msgs/PointStamped";
}

void StreamConverter::checkType(const std::string& type) {
  if (type_ == type) return;
  if (!type_.empty()) {
    throw InvalidArgument("topic " + topic_ + " changed type from " + type_ + " to " + type);
  }
  const std::vector<std::string>& supported = supportedTypes(role_);
  if (std::find(supported.begin(), supported.end(), type) == supported.end()) {
    throw InvalidArgument("topic " + topic_ + " has type " + type + ", which is not a supported " +
                          (role_ == StreamRole::kLocal ? "local pose" : "global pose or position") +
                          " type (supported: " + joined(supported) + ")");
  }
  if (type == "tf2_msgs/TFMessage") {
    if (parent_frame_.empty() || child_frame_.empty()) {
      const std::string prefix = role_ == StreamRole::kLocal ? "~local" : "~global";
      throw InvalidArgument("topic " + topic_ + " is a tf2_msgs/TFMessage topic: set " + prefix + "_parent_frame and " +
                            prefix + "_child_frame");
    }
    tf_ = std::make_unique<TfChainSampler>(parent_frame_, child_frame_);
    for (const tf2_msgs::TFMessage& s : statics_) tf_->addStatic(s);
  }
  statics_.clear();
  type_ = type;
}

void StreamConverter::addStatic(const tf2_msgs::TFMessage& message) {
  if (tf_) {
    tf_->addStatic(message);
  } else if (type_.empty()) {
    statics_.push_back(message);  // /tf_static is latched: it often arrives before the stream's first message
  }
}

std::vector<Sample> StreamConverter::convertTf(const tf2_msgs::TFMessage& message) {
  std::vector<Sample> samples;
  const std::size_t dropped_before = tf_->dropped();
  for (const auto& [t_ns, T] : tf_->add(message)) {
    Sample s;
    s.t_ns = t_ns;
    s.T = T;
    samples.push_back(s);
  }
  counts_.tf_unresolved += tf_->dropped() - dropped_before;
  return samples;
}

std::vector<Sample> StreamConverter::convert(const topic_tools::ShapeShifter& message, const ros::Time& receipt) {
  checkType(message.getDataType());
  ++counts_.messages;
  const auto stampOf = [&](const ros::Time& header) {
    return static_cast<Timestamp>((use_receipt_time_ ? receipt : header).toNSec());
  };
  if (usesTf()) {
    std::vector<Sample> samples = convertTf(*message.instantiate<tf2_msgs::TFMessage>());
    if (use_receipt_time_) {
      // Every pose of one message then shares the receipt stamp; the calibrator keeps the first.
      for (Sample& s : samples) s.t_ns = static_cast<Timestamp>(receipt.toNSec());
    }
    counts_.samples += samples.size();
    return samples;
  }

  Sample s;
  std::optional<SE3> T;
  std::string why;
  if (type_ == "nav_msgs/Odometry") {
    const auto m = message.instantiate<nav_msgs::Odometry>();
    T = io::poseFromRos(m->pose.pose, why);
    s.t_ns = stampOf(m->header.stamp);
    s.pose_covariance = io::poseCovarianceFromRos(m->pose.covariance);
  } else if (type_ == "geometry_msgs/PoseStamped") {
    const auto m = message.instantiate<geometry_msgs::PoseStamped>();
    T = io::poseFromRos(m->pose, why);
    s.t_ns = stampOf(m->header.stamp);
  } else if (type_ == "geometry_msgs/PoseWithCovarianceStamped") {
    const auto m = message.instantiate<geometry_msgs::PoseWithCovarianceStamped>();
    T = io::poseFromRos(m->pose.pose, why);
    s.t_ns = stampOf(m->header.stamp);
    s.pose_covariance = io::poseCovarianceFromRos(m->pose.covariance);
  } else if (type_ == "geometry_msgs/TransformStamped") {
    const auto m = message.instantiate<geometry_msgs::TransformStamped>();
    T = io::poseFromRos(m->transform, why);
    s.t_ns = stampOf(m->header.stamp);
  } else if (type_ == "sensor_msgs/NavSatFix") {
    const auto m = message.instantiate<sensor_msgs::NavSatFix>();
    s.is_position = true;
    s.t_ns = stampOf(m->header.stamp);
    const io::NavSatFixToEnu::Outcome outcome = enu_.convert(*m, s.r, s.position_covariance);
    if (outcome == io::NavSatFixToEnu::Outcome::kNoFix) {
      ++counts_.no_fix;
      return {};
    }
    if (outcome == io::NavSatFixToEnu::Outcome::kInvalid) {
      ++counts_.invalid;
      return {};
    }
    ++counts_.samples;
    return {s};
  } else if (type_ == "geometry_msgs/PointStamped") {
    const auto m = message.instantiate<geometry_msgs::PointStamped>();
    s.is_position = true;
    s.t_ns = stampOf(m->header.stamp);
    s.r = Eigen::Vector3d(m->point.x, m->point.y, m->point.z);
    if (!s.r.allFinite()) {
      ++counts_.invalid;
      return {};
    }
    ++counts_.samples;
    return {s};
  }
  if (!T) {
    ++counts_.invalid;
    return {};
  }
  s.T = *T;
  ++counts_.samples;
  return {s};
}

}  // namespace obscal::ros_node
