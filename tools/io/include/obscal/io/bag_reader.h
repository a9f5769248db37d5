// Reading pose, position and IMU streams from ROS 1 bags (rosbag C++ API). ROS adapter: the only
// part of obscal's input layer that includes ROS headers (in its source file, not here).
//
// Supported pose topic types: nav_msgs/Odometry (pose, pose covariance and the body twist),
// geometry_msgs/PoseStamped, geometry_msgs/PoseWithCovarianceStamped, geometry_msgs/TransformStamped,
// tf2_msgs/TFMessage (needs BagReadOptions::parent_frame and child_frame; /tf and /tf_static are
// both loaded into a tf2 buffer, so the pair may be joined through static transforms, and a pose is
// produced at every stamp of the dynamic transforms on the chain).
// Position topic types: sensor_msgs/NavSatFix (fixes with status < STATUS_FIX skipped and counted;
// converted to a local east-north-up frame with GeographicLib's LocalCartesian around the first
// valid fix, or around BagReadOptions::enu_origin), geometry_msgs/PointStamped.
// IMU: sensor_msgs/Imu.
// Each message is converted by io::sampleOf (ros_message_sample.h) and TFMessage pairs are chained by
// io::TfChainSampler (tf_chain_sampler.h), both shared with the ROS node: a message means the same
// in a bag and on a live topic.
//
// Stamps: the header stamp, or the bag's record time with BagReadOptions::use_record_time.
// Covariances: ROS orders pose covariance (x, y, z, rot_x, rot_y, rot_z); obscal's is rotation
// first, so the blocks are swapped. A covariance that is all zero, non-finite or not positive
// definite is reported absent (has_covariance false), so the caller substitutes configured noise.
// Samples are sorted and stray stamps rejected as in pose_files.h; messages repeating a stamp are
// dropped and counted whatever their value (drivers repeat header stamps), keeping the first.
// Before librosbag sees a file, its structure is validated (bag_validation.h).
// Errors: InputError naming the bag and topic: missing/unreadable file, not a bag, truncated or
// corrupted bag, absent topic (the message lists the topics present and their types), unsupported
// type (lists the supported ones), empty topic, and invalid messages (NaN, non-unit quaternion) as
// in pose_files.h (thrown, or skipped and counted with ReadOptions::skip_invalid_lines).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "obscal/io/imu_files.h"
#include "obscal/io/pose_files.h"
#include "obscal/core/body_twist.h"

namespace obscal::io {

struct BagTopicInfo {
  std::string name;
  std::string type;
  std::size_t messages = 0;
};

struct GeodeticPoint {
  double latitude_deg = 0.0;
  double longitude_deg = 0.0;
  double altitude_m = 0.0;
};

struct BagReadOptions {
  bool use_record_time = false;
  std::string parent_frame;  // for tf2_msgs/TFMessage topics
  std::string child_frame;
  std::optional<GeodeticPoint> enu_origin;  // for NavSatFix; default: the first valid fix
  ReadOptions read;
};

struct BagPose {
  StampedPose pose;
  bool has_covariance = false;
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Zero();  // (rotation, position)
  bool has_twist = false;                                                       // nav_msgs/Odometry only
  BodyTwist twist;
};

struct BagPosition {
  StampedPosition position;
  bool has_covariance = false;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
};

struct BagPositionStream {
  std::vector<BagPosition> positions;
  std::optional<GeodeticPoint> enu_origin;  // set for NavSatFix input
  std::size_t skipped_no_fix = 0;
};

std::vector<BagTopicInfo> listBagTopics(const std::string& bag_path);
// Whether readBagPositions reads a topic of this type (NavSatFix, PointStamped) rather than readBagPoses.
bool isPositionTopicType(const std::string& message_type);

std::vector<BagPose> readBagPoses(const std::string& bag_path, const std::string& topic,
                                  const BagReadOptions& options = {}, ReadReport* report = nullptr);
BagPositionStream readBagPositions(const std::string& bag_path, const std::string& topic,
                                   const BagReadOptions& options = {}, ReadReport* report = nullptr);
std::vector<ImuReading> readBagImu(const std::string& bag_path, const std::string& topic,
                                   const BagReadOptions& options = {}, ReadReport* report = nullptr);

// The bare poses of readBagPoses, for callers that need only the trajectory.
std::vector<StampedPose> posesOf(const std::vector<BagPose>& poses);

}  // namespace obscal::io
