// Converts the messages of one subscribed topic (received as topic_tools::ShapeShifter, so that the
// node accepts every type the offline tool reads without being told the type) into obscal samples.
//
// Types: local stream: nav_msgs/Odometry, geometry_msgs/PoseStamped, PoseWithCovarianceStamped,
// TransformStamped, tf2_msgs/TFMessage (needs a parent and child frame; obscal/io/tf_chain_sampler.h).
// Global stream: any of those, or sensor_msgs/NavSatFix (ENU around the first valid fix) or
// geometry_msgs/PointStamped. The type dispatch, conversions and TF chaining are the bag reader's
// (obscal/io/ros_message_sample.h, tf_chain_sampler.h).
// Stamps: header stamps, or the time of receipt (ros::Time::now(), the played clock under
// use_sim_time) with use_record_time. An unsupported type, or a topic whose type changes, throws
// InvalidArgument naming the topic and the supported types: a configuration error, not a bad sample.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <ros/time.h>
#include <tf2_msgs/TFMessage.h>
#include <topic_tools/shape_shifter.h>

#include "obscal/calib/calibrator_options.h"
#include "obscal/core/se3.h"
#include "obscal/core/time.h"
#include "obscal/io/bag_reader.h"
#include "obscal/io/ros_message_conversion.h"
#include "obscal/io/tf_chain_sampler.h"

namespace obscal::ros_node {

enum class StreamRole { kLocal, kGlobal };

struct Sample {
  Timestamp t_ns = 0;
  GlobalSensorKind kind = GlobalSensorKind::kPose;  // kPosition: a position (GPS, point), not a pose
  SE3 T;                     // pose samples
  Eigen::Vector3d r = Eigen::Vector3d::Zero();  // position samples
  std::optional<Eigen::Matrix<double, 6, 6>> pose_covariance;  // (rotation, position)
  std::optional<Eigen::Matrix3d> position_covariance;
};

struct StreamCounts {
  std::size_t messages = 0;
  std::size_t samples = 0;
  std::size_t invalid = 0;  // non-finite values, non-unit quaternions, invalid fixes, another definition of the type
  std::size_t no_fix = 0;   // NavSatFix with status < STATUS_FIX
  std::size_t tf_unresolved = 0;
};

class StreamConverter {
 public:
  StreamConverter(StreamRole role, std::string topic, std::string parent_frame, std::string child_frame,
                  bool use_receipt_time);

  std::vector<Sample> convert(const topic_tools::ShapeShifter& message, const ros::Time& receipt);
  void addStatic(const tf2_msgs::TFMessage& message);

  const std::string& topic() const { return topic_; }
  const std::string& type() const { return type_; }  // empty until the first message
  // True once a message has shown that this stream carries positions (only the global one can).
  bool isPositionStream() const;
  bool usesTf() const { return type_ == "tf2_msgs/TFMessage"; }
  const StreamCounts& counts() const { return counts_; }
  const std::optional<io::GeodeticPoint>& enuOrigin() const { return enu_.origin(); }

  static const std::vector<std::string>& supportedTypes(StreamRole role);

 private:
  void checkType(const std::string& type);
  std::vector<Sample> convertTf(const tf2_msgs::TFMessage& message);

  StreamRole role_;
  std::string topic_, parent_frame_, child_frame_;
  bool use_receipt_time_;
  std::string type_;
  StreamCounts counts_;
  io::NavSatFixToEnu enu_;
  std::unique_ptr<io::TfChainSampler> tf_;
  std::vector<tf2_msgs::TFMessage> statics_;  // kept until the stream's type is known
};

}  // namespace obscal::ros_node
