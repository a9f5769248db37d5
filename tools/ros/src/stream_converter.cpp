#include "stream_converter.h"

#include <algorithm>

#include "obscal/core/errors.h"
#include "obscal/io/ros_message_sample.h"

namespace obscal::ros_node {

const std::vector<std::string>& StreamConverter::supportedTypes(StreamRole role) {
  static const std::vector<std::string> global_types = [] {
    std::vector<std::string> types = io::poseMessageTypes();
    types.insert(types.end(), io::positionMessageTypes().begin(), io::positionMessageTypes().end());
    return types;
  }();
  return role == StreamRole::kLocal ? io::poseMessageTypes() : global_types;
}

StreamConverter::StreamConverter(StreamRole role, std::string topic, std::string parent_frame, std::string child_frame,
                                 bool use_receipt_time)
    : role_(role),
      topic_(std::move(topic)),
      parent_frame_(std::move(parent_frame)),
      child_frame_(std::move(child_frame)),
      use_receipt_time_(use_receipt_time) {}

bool StreamConverter::isPositionStream() const { return io::isPositionMessageType(type_); }

void StreamConverter::checkType(const std::string& type) {
  if (type_ == type) return;
  if (!type_.empty()) {
    throw InvalidArgument("topic " + topic_ + " changed type from " + type_ + " to " + type);
  }
  const std::vector<std::string>& supported = supportedTypes(role_);
  if (std::find(supported.begin(), supported.end(), type) == supported.end()) {
    throw InvalidArgument("topic " + topic_ + " has type " + type + ", which is not a supported " +
                          (role_ == StreamRole::kLocal ? "local pose" : "global pose or position") +
                          " type (supported: " + io::typeList(supported) + ")");
  }
  if (type == io::kTfMessageType) {
    if (parent_frame_.empty() || child_frame_.empty()) {
      const std::string prefix = role_ == StreamRole::kLocal ? "~local" : "~global";
      throw InvalidArgument("topic " + topic_ + " is a tf2_msgs/TFMessage topic: set " + prefix + "_parent_frame and " +
                            prefix + "_child_frame");
    }
    tf_ = std::make_unique<io::TfChainSampler>(parent_frame_, child_frame_);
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
    const auto tf = io::messageAs<tf2_msgs::TFMessage>(message);
    if (!tf) {
      ++counts_.invalid;
      return {};
    }
    std::vector<Sample> samples = convertTf(*tf);
    if (use_receipt_time_) {
      // Every pose of one message then shares the receipt stamp; the calibrator keeps the first.
      for (Sample& s : samples) s.t_ns = static_cast<Timestamp>(receipt.toNSec());
    }
    counts_.samples += samples.size();
    return samples;
  }

  const io::RosSample m = io::sampleOf(message, enu_);
  if (m.kind == io::RosSample::Kind::kNoFix) {
    ++counts_.no_fix;
    return {};
  }
  if (m.kind == io::RosSample::Kind::kInvalid) {
    ++counts_.invalid;
    return {};
  }
  Sample s;
  s.t_ns = stampOf(m.header_stamp);
  s.kind = m.kind == io::RosSample::Kind::kPosition ? GlobalSensorKind::kPosition : GlobalSensorKind::kPose;
  s.T = m.T;
  s.r = m.r;
  s.pose_covariance = m.pose_covariance;
  s.position_covariance = m.position_covariance;
  ++counts_.samples;
  return {s};
}

}  // namespace obscal::ros_node
