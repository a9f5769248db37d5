// The interpolation rules of Trajectory (trajectory.h) as free functions on knots, so that a
// container other than a Trajectory (the calibrator's growing local stream) interpolates exactly as
// a Trajectory over the same knots would, without building one per query.
//
// Contract
//   Knots are StampedPose with strictly increasing, plausible stamps (trajectory.h); the caller
//   guarantees it. Times are seconds between knots (positive).
//   knotVelocityWorld: the three-point velocity at a knot from its neighbours (second order, also for
//     uneven spacing), v = w_+ (r_next - r)/h_+ + w_- (r - r_prev)/h_-, w_+ = h_-/(h_+ + h_-),
//     w_- = h_+/(h_+ + h_-); one-sided (the segment's velocity) when a neighbour is missing.
//   interpolatePose: within the segment [a, b] at alpha = (t - t_a)/(t_b - t_a) in [0, 1]:
//     rotation C_a Exp(alpha Log(C_a^T C_b)), position the cubic Hermite through r_a, r_b with the
//     knot velocities v_a, v_b.
#pragma once

#include <Eigen/Core>

#include "obscal/core/se3.h"
#include "obscal/core/trajectory.h"

namespace obscal {

// `previous` or `next` may be nullptr (an end of the knots), not both.
Eigen::Vector3d knotVelocityWorld(const StampedPose* previous, const StampedPose& knot, const StampedPose* next);

// The Hermite position of the segment at alpha with duration h (seconds).
Eigen::Vector3d hermitePosition(const Eigen::Vector3d& r_a, const Eigen::Vector3d& v_a, const Eigen::Vector3d& r_b,
                                const Eigen::Vector3d& v_b, double alpha, double h);

SE3 interpolatePose(const StampedPose& a, const Eigen::Vector3d& v_a, const StampedPose& b, const Eigen::Vector3d& v_b,
                    Timestamp t_ns);

}  // namespace obscal
