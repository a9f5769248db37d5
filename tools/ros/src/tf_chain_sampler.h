// Poses of a parent -> child frame pair from a live tf2_msgs/TFMessage stream, the streaming
// counterpart of the bag reader's TFMessage support (bag_reader.h): the pair may be joined through
// several transforms, static ones included, and a pose is produced at every stamp of a dynamic
// transform at which the chain can be evaluated.
//
// Streaming: a stamp whose lookup fails (typically because another link of the chain has not yet
// arrived for that time) is kept and retried when more transforms come in; stamps are emitted in
// increasing order only, and a stamp still not resolvable kPendingHorizon after the newest one is
// dropped (it is not on the chain, or a link is missing) and counted.
#pragma once

#include <cstddef>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <tf2/buffer_core.h>
#include <tf2_msgs/TFMessage.h>

#include "obscal/core/se3.h"
#include "obscal/core/time.h"

namespace obscal::ros_node {

class TfChainSampler {
 public:
  static constexpr double kPendingHorizonS = 1.0;

  TfChainSampler(std::string parent_frame, std::string child_frame);

  void addStatic(const tf2_msgs::TFMessage& message);
  // Adds dynamic transforms and returns the poses T_parent_child that became available, in time order.
  std::vector<std::pair<Timestamp, SE3>> add(const tf2_msgs::TFMessage& message);

  std::size_t dropped() const { return dropped_; }

 private:
  std::string parent_, child_;
  tf2::BufferCore buffer_;
  std::set<ros::Time> pending_;
  ros::Time last_emitted_;
  std::size_t dropped_ = 0;
};

}  // namespace obscal::ros_node
