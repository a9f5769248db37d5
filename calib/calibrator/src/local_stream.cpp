#include "local_stream.h"

#include <algorithm>
#include <iterator>

#include "obscal/core/errors.h"
#include "obscal/core/pose_interpolation.h"

namespace obscal::detail {

Eigen::Vector3d LocalStream::knotVelocity(std::size_t k) const {
  return knotVelocityWorld(k > 0 ? &poses_[k - 1] : nullptr, poses_[k], k + 1 < poses_.size() ? &poses_[k + 1] : nullptr);
}

SE3 LocalStream::poseAt(Timestamp t) const {
  if (poses_.size() < 2 || !covers(t)) {
    throw OutOfRange("LocalStream: time " + std::to_string(t) + " ns is outside the buffered local poses");
  }
  // The segment whose right knot is the first strictly after t (the last segment for t == back),
  // as Trajectory::poseAt locates it.
  const auto after = std::upper_bound(poses_.begin(), poses_.end(), t,
                                      [](Timestamp v, const StampedPose& p) { return v < p.t_ns; });
  const std::size_t right = std::min<std::size_t>(static_cast<std::size_t>(after - poses_.begin()), poses_.size() - 1);
  const std::size_t left = right - 1;
  return interpolatePose(poses_[left], knotVelocity(left), poses_[right], knotVelocity(right), t);
}

std::optional<std::pair<SE3, BodyTwist>> LocalStream::at(Timestamp t) const {
  if (poses_.size() < 2 || !covers(t)) return std::nullopt;
  const Timestamp h = fromSeconds(kTwistHalfWindow);
  const Timestamp before = std::max(frontTime(), t - h);
  const Timestamp after = std::min(backTime(), t + h);
  const SE3 T = poseAt(t);
  const SE3 T_before = poseAt(before);
  const SE3 T_after = poseAt(after);
  const double span = toSeconds(after - before);
  BodyTwist twist;
  if (span > 0.0) {
    twist.omega_ba_b = (T_before.rotation().inverse() * T_after.rotation()).Log() / span;
    twist.v_ba_b = T.rotation().matrix().transpose() * (T_after.translation() - T_before.translation()) / span;
  }
  return std::make_pair(T, twist);
}

bool LocalStream::inGap(Timestamp t) const {
  const auto after = std::lower_bound(poses_.begin(), poses_.end(), t,
                                      [](const StampedPose& p, Timestamp v) { return p.t_ns < v; });
  if (after == poses_.begin() || after == poses_.end()) return false;
  return toSeconds(after->t_ns - std::prev(after)->t_ns) > max_gap_s_;
}

std::vector<Timestamp> LocalStream::stamps() const {
  std::vector<Timestamp> out;
  out.reserve(poses_.size());
  for (const StampedPose& p : poses_) out.push_back(p.t_ns);
  return out;
}

Trajectory LocalStream::trajectory() const { return Trajectory(std::vector<StampedPose>(poses_.begin(), poses_.end())); }

void LocalStream::trimBefore(Timestamp t) {
  while (poses_.size() > kMinimumKept && poses_[4].t_ns < t) poses_.pop_front();
}

}  // namespace obscal::detail
