#include "obscal/io/tf_chain_sampler.h"

#include <tf2/exceptions.h>

#include "obscal/io/ros_message_conversion.h"

namespace obscal::io {

TfChainSampler::TfChainSampler(std::string parent_frame, std::string child_frame, double cache_s)
    : parent_(std::move(parent_frame)), child_(std::move(child_frame)), buffer_(ros::Duration(cache_s)) {}

void TfChainSampler::addStatic(const tf2_msgs::TFMessage& message) {
  for (const geometry_msgs::TransformStamped& t : message.transforms) buffer_.setTransform(t, "tf_static", true);
}

void TfChainSampler::insert(const tf2_msgs::TFMessage& message) {
  for (const geometry_msgs::TransformStamped& t : message.transforms) {
    // setTransform rejects malformed transforms itself (logged by tf2); such a stamp simply never resolves.
    buffer_.setTransform(t, "tf", false);
    if (t.header.stamp > last_emitted_) pending_.insert(t.header.stamp);
  }
}

template <typename KeepWaiting>
std::vector<std::pair<Timestamp, SE3>> TfChainSampler::resolve(KeepWaiting keep_waiting) {
  std::vector<std::pair<Timestamp, SE3>> poses;
  for (auto it = pending_.begin(); it != pending_.end();) {
    try {
      const geometry_msgs::TransformStamped t = buffer_.lookupTransform(parent_, child_, *it);
      std::string why;
      if (const auto T = poseFromRos(t.transform, why)) {
        poses.emplace_back(static_cast<Timestamp>(it->toNSec()), *T);
      } else {
        ++dropped_;
      }
      last_emitted_ = *it;
      it = pending_.erase(it);
    } catch (const tf2::TransformException&) {
      if (keep_waiting(*it)) break;  // may resolve later; keep the order
      ++dropped_;
      it = pending_.erase(it);
    }
  }
  return poses;
}

std::vector<std::pair<Timestamp, SE3>> TfChainSampler::add(const tf2_msgs::TFMessage& message) {
  insert(message);
  const ros::Time newest = pending_.empty() ? ros::Time() : *pending_.rbegin();
  return resolve([&](const ros::Time& stamp) { return (newest - stamp).toSec() <= kPendingHorizonS; });
}

std::vector<std::pair<Timestamp, SE3>> TfChainSampler::finish() {
  return resolve([](const ros::Time&) { return false; });
}

}  // namespace obscal::io
