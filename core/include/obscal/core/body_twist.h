// The body's instantaneous twist: what drives SE(3) kinematics (docs/derivations.md (D20)) and shifts a pose by a
// small time offset (models/global_pose.h).
#pragma once

#include <Eigen/Core>

namespace obscal {

// Angular and linear velocity of the body b relative to the world a, both resolved in b:
// dC_ab/dt = C_ab omega_ba_b^x and dr_ba_a/dt = C_ab v_ba_b (a nav_msgs/Odometry twist).
struct BodyTwist {
  Eigen::Vector3d omega_ba_b = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_ba_b = Eigen::Vector3d::Zero();
};

}  // namespace obscal
