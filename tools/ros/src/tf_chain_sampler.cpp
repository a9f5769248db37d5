#include "tf_chain_sampler.h"

#include <tf2/exceptions.h>

#include "obscal/io/ros_message_conversion.h"

namespace obscal::ros_node {

// The buffer must hold more than the pending horizon, so that a retried stamp is still covered.
TfChainSampler::TfChainSampler(std::string parent_frame, std::string child_frame)
    : parent_(std::move(parent_frame)), child_(std::move(child_frame)), buffer_(ros::Duration(10.0 * kPendingHorizonS)) {}

void TfChainSampler::addStatic(const tf2_msgs::TFMessage& message) {
  for (const geometry_msgs::TransformStamped& t : message.transforms) buffer_.setTransform(t, "tf_static", true);
}

std::vector<std::pair<Timestamp, SE3>> TfChainSampler::add(const tf2_msgs::TFMessage& message) {
  for (const geometry_msgs::TransformStamped& t : message.transforms) {
    // setTransform rejects malformed transforms itself (logged by tf2); such a stamp simply never resolves.
    buffer_.setTransform(t, "topic", false);
    if (t.header.stamp > last_emitted_) pending_.insert(t.header.stamp);
  }
  std::vector<std::pair<Timestamp, SE3>> poses;
  const ros::Time newest = pending_.empty() ? ros::Time() : *pending_.rbegin();
  for (auto it = pending_.begin(); it != pending_.end();) {
    try {
      const geometry_msgs::TransformStamped t = buffer_.lookupTransform(parent_, child_, *it);
      std::string why;
      if (const auto T = io::poseFromRos(t.transform, why)) {
        poses.emplace_back(static_cast<Timestamp>(it->toNSec()), *T);
      } else {
        ++dropped_;
      }
      last_emitted_ = *it;
      it = pending_.erase(it);
    } catch (const tf2::TransformException&) {
      if ((newest - *it).toSec() <= kPendingHorizonS) break;  // may resolve later; keep the order
      ++dropped_;
      it = pending_.erase(it);
    }
  }
  return poses;
}

}  // namespace obscal::ros_node
