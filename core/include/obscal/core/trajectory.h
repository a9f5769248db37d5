// A time-stamped SE(3) trajectory T_ab(t) with interpolation and body velocities.
//
// Contract
//   Built from at least two poses whose int64-nanosecond stamps strictly increase and are plausible
//   (|t| <= kMaxPlausibleStampNs, core/time.h, so no stamp difference overflows); otherwise the
//   constructor throws InvalidArgument naming the offending index. Every query takes a time inside
//   [startTime(), endTime()] and throws OutOfRange, naming the time and the span, otherwise.
//
// Interpolation (between knots i and i+1, alpha = (t - t_i)/(t_{i+1} - t_i)):
//   rotation  C(t) = C_i Exp(alpha Log(C_i^T C_{i+1}))   (constant body rate within a segment);
//   position  cubic Hermite through r_i, r_{i+1} with the knot velocities below, so r is C^1.
//   Both rules are the free functions of pose_interpolation.h, shared with the calibrator's local stream.
// Velocities:
//   at each knot, the three-point (second-order, also for uneven spacing) finite difference:
//   world linear velocity v_i = w_+ (r_{i+1} - r_i)/h_+ + w_- (r_i - r_{i-1})/h_-,
//   body angular velocity w_i = w_+ Log(C_i^T C_{i+1})/h_+ + w_- Log(C_{i-1}^T C_i)/h_-,
//   with w_+ = h_-/(h_+ + h_-), w_- = h_+/(h_+ + h_-); one-sided at the two ends.
//   linearVelocityWorld(t) is the derivative of the Hermite position; angularVelocityBody(t)
//   interpolates the knot rates linearly. Both are continuous in t.
//   Body angular velocity omega_b^{ba} satisfies C_ab_dot = C_ab omega^x.
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "obscal/core/se3.h"
#include "obscal/core/time.h"

namespace obscal {

struct StampedPose {
  Timestamp t_ns = 0;
  SE3 T_ab;
};

// A stamped position sample, e.g. of a GPS antenna: r_ca_a at t_ns.
struct StampedPosition {
  Timestamp t_ns = 0;
  Eigen::Vector3d r = Eigen::Vector3d::Zero();
};

class Trajectory {
 public:
  explicit Trajectory(std::vector<StampedPose> poses);

  Timestamp startTime() const { return poses_.front().t_ns; }
  Timestamp endTime() const { return poses_.back().t_ns; }
  std::size_t size() const { return poses_.size(); }
  const std::vector<StampedPose>& poses() const { return poses_; }
  bool contains(Timestamp t_ns) const { return t_ns >= startTime() && t_ns <= endTime(); }

  SE3 poseAt(Timestamp t_ns) const;
  Eigen::Vector3d angularVelocityBody(Timestamp t_ns) const;
  Eigen::Vector3d linearVelocityWorld(Timestamp t_ns) const;
  // C_ab(t)^T r_dot(t): the linear velocity resolved in the body frame.
  Eigen::Vector3d linearVelocityBody(Timestamp t_ns) const;

 private:
  struct Segment {
    std::size_t i;  // left knot
    double alpha;   // in [0, 1]
    double h;       // segment duration in seconds
  };
  Segment locate(Timestamp t_ns) const;

  std::vector<StampedPose> poses_;
  std::vector<Eigen::Vector3d> knot_velocity_world_;
  std::vector<Eigen::Vector3d> knot_rate_body_;
};

}  // namespace obscal
