// The calibrator's buffer of the local (odometry) stream: the poses that keyframes still need,
// their interpolation, body twists and gaps.
//
// Contract
//   push() takes poses in strictly increasing time (the caller rejects the rest). A query at a time
//   inside [front, back] interpolates exactly as a Trajectory over the buffered poses would
//   (pose_interpolation.h), from the four knots around the query, without copying the buffer.
//   trimBefore(t) drops old poses but keeps at least kMinimumKept, and keeps the four poses before
//   `t` so that the interpolation at t and its knot velocities are unchanged by the trimming.
//   Memory: one StampedPose (64 bytes) per buffered pose.
#pragma once

#include <cstddef>
#include <deque>
#include <optional>
#include <utility>
#include <vector>

#include "obscal/core/se3.h"
#include "obscal/core/time.h"
#include "obscal/core/trajectory.h"
#include "obscal/core/body_twist.h"

namespace obscal::detail {

class LocalStream {
 public:
  // The body twist (docs/derivations.md (D36)) is a central difference over +-kTwistHalfWindow
  // (shortened near the ends of the buffer): wide enough that pose noise of the odometry does not
  // dominate it (differencing neighbouring samples would amplify it by the sample rate), short
  // enough for the first-order time shift it feeds.
  static constexpr double kTwistHalfWindow = 0.1;
  static constexpr std::size_t kMinimumKept = 8;

  explicit LocalStream(double max_gap_s) : max_gap_s_(max_gap_s) {}

  void push(const StampedPose& pose) { poses_.push_back(pose); }
  bool empty() const { return poses_.empty(); }
  std::size_t size() const { return poses_.size(); }
  Timestamp frontTime() const { return poses_.front().t_ns; }
  Timestamp backTime() const { return poses_.back().t_ns; }
  bool covers(Timestamp t) const { return !poses_.empty() && t >= frontTime() && t <= backTime(); }

  // T_ob at t; t must be covered.
  SE3 poseAt(Timestamp t) const;
  // Pose and body twist at t, or nothing when t is not covered (or fewer than two poses).
  std::optional<std::pair<SE3, BodyTwist>> at(Timestamp t) const;
  // True when t falls between two poses further apart than the maximum gap.
  bool inGap(Timestamp t) const;
  std::vector<Timestamp> stamps() const;
  // A copy of the buffer as a Trajectory (for the initialisation's searches).
  Trajectory trajectory() const;
  void trimBefore(Timestamp t);

 private:
  Eigen::Vector3d knotVelocity(std::size_t k) const;

  std::deque<StampedPose> poses_;
  double max_gap_s_;
};

}  // namespace obscal::detail
