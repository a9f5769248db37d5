// The nominal body motion an observability check is evaluated on.
//
// Contract
//   A MotionSample is the body pose T_ab at body time t_ns with its instantaneous twist (body angular
//   velocity omega_ba_b and linear velocity v_ba_b, both resolved in b; obscal/core/body_twist.h).
//   A window is a vector of samples in strictly increasing time. samplesFromTrajectory takes every
//   knot of the trajectory inside [start_ns, end_ns], with the trajectory's knot velocities
//   (core/trajectory.h: second-order finite differences), and throws InvalidArgument if the span holds
//   fewer than two knots.
#pragma once

#include <vector>

#include "obscal/core/se3.h"
#include "obscal/core/time.h"
#include "obscal/core/trajectory.h"
#include "obscal/core/body_twist.h"

namespace obscal {

struct MotionSample {
  Timestamp t_ns = 0;
  SE3 T_ab;
  BodyTwist twist;

  Eigen::Vector3d v_ba_a() const { return T_ab.rotation().matrix() * twist.v_ba_b; }
};

std::vector<MotionSample> samplesFromTrajectory(const Trajectory& trajectory, Timestamp start_ns, Timestamp end_ns);
std::vector<MotionSample> samplesFromTrajectory(const Trajectory& trajectory);

// Throws InvalidArgument unless the window has at least two samples with strictly increasing stamps.
void validateWindow(const std::vector<MotionSample>& window);

}  // namespace obscal
