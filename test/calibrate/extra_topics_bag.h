// The message types the simulator's bag writer does not produce, appended to a bag from the
// simulator's streams with the rosbag C++ API, so that obscal_calibrate can be run on every type it
// reads. Each message is stamped (header and record time) with its sample's own clock.
#pragma once

#include <string>
#include <vector>

#include "obscal/core/trajectory.h"
#include "obscal/simulation/sensor_streams.h"

namespace obscal::test {

struct ExtraTopics {
  std::string pose_stamped = "/local/pose";                        // geometry_msgs/PoseStamped
  std::string pose_with_covariance = "/local/pose_with_covariance";  // geometry_msgs/PoseWithCovarianceStamped
  std::string transform_stamped = "/local/transform";              // geometry_msgs/TransformStamped
  std::string tf = "/tf";                                          // tf2_msgs/TFMessage, tf_parent -> tf_child
  std::string tf_parent = "odom";
  std::string tf_child = "base_link";
  std::string point_stamped = "/global/point";                     // geometry_msgs/PointStamped
};

// Appends the local poses T_ab under every local type of ExtraTopics and the positions r_ca_a as
// PointStamped. Throws obscal::Error if the bag cannot be opened for appending.
void appendExtraTopics(const std::string& bag_path, const std::vector<StampedPose>& local,
                       const std::vector<simulation::GlobalPositionSample>& positions,
                       const ExtraTopics& topics = ExtraTopics());

// Appends a sensor_msgs/NavSatFix topic whose every fix has status STATUS_NO_FIX (a GPS that never
// saw the sky): the topic is present but holds no usable message.
void appendNoFixTopic(const std::string& bag_path, const std::string& topic,
                      const std::vector<simulation::GlobalPositionSample>& positions);

}  // namespace obscal::test
