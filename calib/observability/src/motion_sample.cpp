#include "obscal/observability/motion_sample.h"

#include <string>

#include "obscal/core/errors.h"

namespace obscal {

std::vector<MotionSample> samplesFromTrajectory(const Trajectory& trajectory, Timestamp start_ns, Timestamp end_ns) {
  std::vector<MotionSample> window;
  for (const StampedPose& pose : trajectory.poses()) {
    if (pose.t_ns < start_ns || pose.t_ns > end_ns) continue;
    MotionSample sample;
    sample.t_ns = pose.t_ns;
    sample.T_ab = pose.T_ab;
    sample.twist.omega_ba_b = trajectory.angularVelocityBody(pose.t_ns);
    sample.twist.v_ba_b = trajectory.linearVelocityBody(pose.t_ns);
    window.push_back(sample);
  }
  validateWindow(window);
  return window;
}

std::vector<MotionSample> samplesFromTrajectory(const Trajectory& trajectory) {
  return samplesFromTrajectory(trajectory, trajectory.startTime(), trajectory.endTime());
}

void validateWindow(const std::vector<MotionSample>& window) {
  if (window.size() < 2) {
    throw InvalidArgument("observability window: needs at least 2 samples, got " + std::to_string(window.size()));
  }
  for (std::size_t k = 0; k < window.size(); ++k) {
    if (k > 0 && window[k].t_ns <= window[k - 1].t_ns) {
      throw InvalidArgument("observability window: stamps must strictly increase at sample " + std::to_string(k));
    }
    if (!window[k].twist.omega_ba_b.allFinite() || !window[k].twist.v_ba_b.allFinite()) {
      throw InvalidArgument("observability window: non-finite twist at sample " + std::to_string(k));
    }
  }
}

}  // namespace obscal
