// Poses of a parent -> child frame pair from tf2_msgs/TFMessage transforms: the one TF chaining of
// the bag reader (bag_reader.h) and the ROS node (tools/ros). The pair may be joined through
// several transforms, static ones included, and a pose is produced at every stamp of a dynamic
// transform at which the chain can be evaluated (tf2's BufferCore, which interpolates each link).
//
// Streaming (add, the node): a stamp whose lookup fails (typically because another link of the
// chain has not yet arrived for that time) is kept and retried when more transforms come in;
// stamps are emitted in increasing order only, and a stamp still not resolvable kPendingHorizonS
// after the newest one is dropped (it is not on the chain, or a link is missing) and counted.
// A whole recording (insert, then finish: the bag reader): every stamp is looked up once all
// transforms are known, and those not on the chain are dropped and counted.
// A stamp of zero ("latest" to tf2) is not a sample. ROS adapter: include only from targets built
// with ROS (tf2 headers).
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

namespace obscal::io {

class TfChainSampler {
 public:
  static constexpr double kPendingHorizonS = 1.0;

  // `cache_s`: how long tf2 keeps each link; more than the pending horizon while streaming, the
  // whole recording for finish().
  TfChainSampler(std::string parent_frame, std::string child_frame, double cache_s = 10.0 * kPendingHorizonS);

  void addStatic(const tf2_msgs::TFMessage& message);
  // Adds dynamic transforms and returns the poses T_parent_child that became available, in time order.
  std::vector<std::pair<Timestamp, SE3>> add(const tf2_msgs::TFMessage& message);
  // Adds dynamic transforms without resolving any stamp yet.
  void insert(const tf2_msgs::TFMessage& message);
  // End of the stream: every pending stamp resolved now or dropped; the poses in time order.
  std::vector<std::pair<Timestamp, SE3>> finish();

  std::size_t dropped() const { return dropped_; }

 private:
  // Resolves pending stamps in order; one that fails stops the pass while `keep_waiting(stamp)`.
  template <typename KeepWaiting>
  std::vector<std::pair<Timestamp, SE3>> resolve(KeepWaiting keep_waiting);

  std::string parent_, child_;
  tf2::BufferCore buffer_;
  std::set<ros::Time> pending_;
  ros::Time last_emitted_;
  std::size_t dropped_ = 0;
};

}  // namespace obscal::io
