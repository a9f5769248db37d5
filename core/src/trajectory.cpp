#include "obscal/core/trajectory.h"

#include <algorithm>
#include <sstream>

#include "obscal/core/errors.h"
#include "obscal/core/pose_interpolation.h"

namespace obscal {
namespace {

Eigen::Vector3d relativeRate(const SO3& from, const SO3& to, double h) { return (from.inverse() * to).Log() / h; }

}  // namespace

Trajectory::Trajectory(std::vector<StampedPose> poses) : poses_(std::move(poses)) {
  if (poses_.size() < 2) {
    throw InvalidArgument("Trajectory: needs at least 2 poses, got " + std::to_string(poses_.size()));
  }
  for (std::size_t k = 1; k < poses_.size(); ++k) {
    if (poses_[k].t_ns <= poses_[k - 1].t_ns) {
      std::ostringstream msg;
      msg << "Trajectory: stamps must strictly increase, but pose " << k << " (t = " << poses_[k].t_ns
          << " ns) does not follow pose " << k - 1 << " (t = " << poses_[k - 1].t_ns << " ns)";
      throw InvalidArgument(msg.str());
    }
    if (!isPlausibleStamp(poses_[k].t_ns) || !isPlausibleStamp(poses_[k - 1].t_ns)) {
      std::ostringstream msg;
      msg << "Trajectory: stamp of pose " << k << " (" << poses_[k].t_ns << " ns) or of pose " << k - 1 << " ("
          << poses_[k - 1].t_ns << " ns) is beyond +-" << kMaxPlausibleStampNs << " ns";
      throw InvalidArgument(msg.str());
    }
  }

  const std::size_t n = poses_.size();
  knot_velocity_world_.resize(n);
  knot_rate_body_.resize(n);
  auto h = [this](std::size_t k) { return toSeconds(poses_[k + 1].t_ns - poses_[k].t_ns); };
  auto segmentRate = [this, &h](std::size_t k) {
    return relativeRate(poses_[k].T_ab.rotation(), poses_[k + 1].T_ab.rotation(), h(k));
  };
  for (std::size_t k = 0; k < n; ++k) {
    knot_velocity_world_[k] =
        knotVelocityWorld(k > 0 ? &poses_[k - 1] : nullptr, poses_[k], k + 1 < n ? &poses_[k + 1] : nullptr);
  }
  knot_rate_body_[0] = segmentRate(0);
  knot_rate_body_[n - 1] = segmentRate(n - 2);
  for (std::size_t k = 1; k + 1 < n; ++k) {
    const double h_minus = h(k - 1);
    const double h_plus = h(k);
    const double w_plus = h_minus / (h_plus + h_minus);
    const double w_minus = h_plus / (h_plus + h_minus);
    knot_rate_body_[k] = w_plus * segmentRate(k) + w_minus * segmentRate(k - 1);
  }
}

Trajectory::Segment Trajectory::locate(Timestamp t_ns) const {
  if (!contains(t_ns)) {
    std::ostringstream msg;
    msg << "Trajectory: time " << t_ns << " ns is outside the span [" << startTime() << ", " << endTime() << "] ns";
    throw OutOfRange(msg.str());
  }
  // First knot strictly after t, clamped so that t == endTime() falls in the last segment.
  auto it = std::upper_bound(poses_.begin(), poses_.end(), t_ns,
                             [](Timestamp t, const StampedPose& p) { return t < p.t_ns; });
  std::size_t right = std::min<std::size_t>(static_cast<std::size_t>(it - poses_.begin()), poses_.size() - 1);
  const std::size_t i = right - 1;
  const Timestamp dt = poses_[i + 1].t_ns - poses_[i].t_ns;
  // t_ns lies in [t_i, t_i+1] and the knots' stamps are plausible (constructor): no overflow.
  return {i, static_cast<double>(t_ns - poses_[i].t_ns) / static_cast<double>(dt), toSeconds(dt)};
}

SE3 Trajectory::poseAt(Timestamp t_ns) const {
  const Segment s = locate(t_ns);
  return interpolatePose(poses_[s.i], knot_velocity_world_[s.i], poses_[s.i + 1], knot_velocity_world_[s.i + 1], t_ns);
}

Eigen::Vector3d Trajectory::angularVelocityBody(Timestamp t_ns) const {
  const Segment s = locate(t_ns);
  return (1.0 - s.alpha) * knot_rate_body_[s.i] + s.alpha * knot_rate_body_[s.i + 1];
}

Eigen::Vector3d Trajectory::linearVelocityWorld(Timestamp t_ns) const {
  const Segment s = locate(t_ns);
  const double a = s.alpha;
  const double a2 = a * a;
  // d/dt of the Hermite basis: (d/dalpha) / h.
  return ((6 * a2 - 6 * a) * poses_[s.i].T_ab.translation() + (3 * a2 - 4 * a + 1) * s.h * knot_velocity_world_[s.i] +
          (-6 * a2 + 6 * a) * poses_[s.i + 1].T_ab.translation() + (3 * a2 - 2 * a) * s.h * knot_velocity_world_[s.i + 1]) /
         s.h;
}

Eigen::Vector3d Trajectory::linearVelocityBody(Timestamp t_ns) const {
  return poseAt(t_ns).rotation().matrix().transpose() * linearVelocityWorld(t_ns);
}

}  // namespace obscal
