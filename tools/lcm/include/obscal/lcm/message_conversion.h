// Translation between obscal's LCM messages (types/*.lcm, package obscal_lcm) and the calibrator's
// inputs and outputs. No estimation here: a message becomes the arguments of one Calibrator::add*
// call, an estimate becomes one status message.
//
// Contract
//   toPose / toPosition throw InvalidArgument when the message cannot be expressed in obscal's
//   types: a quaternion that is not finite or not of unit norm (within 1e-3, the tolerance
//   obscal_calibrate uses for file input; it is then normalised). Non-finite positions and bad
//   covariances pass through: the calibrator rejects and counts them by its own rules.
//   toImu never throws: non-finite rates or accelerations pass through like non-finite positions
//   (the calibrator rejects and counts them, as the file and bag readers refuse them).
#pragma once

#include <optional>

#include <Eigen/Core>

#include "obscal/calib/calibration_result.h"
#include "obscal/core/se3.h"
#include "obscal/core/time.h"
#include "obscal/models/global_pose.h"
#include "obscal_lcm/calibration_status_t.hpp"
#include "obscal_lcm/imu_with_covariance_t.hpp"
#include "obscal_lcm/pose_with_covariance_t.hpp"
#include "obscal_lcm/position_with_covariance_t.hpp"

namespace obscal::lcm_bridge {

struct PoseInput {
  Timestamp t_ns = 0;
  SE3 T;
  std::optional<Matrix6d> covariance;  // rotation first
};

struct PositionInput {
  Timestamp t_ns = 0;
  Eigen::Vector3d r = Eigen::Vector3d::Zero();
  std::optional<Eigen::Matrix3d> covariance;
};

// One IMU reading in the body frame; the covariances are both present (has_covariance) or both absent.
struct ImuInput {
  Timestamp t_ns = 0;
  Eigen::Vector3d gyro = Eigen::Vector3d::Zero();   // rad/s
  Eigen::Vector3d accel = Eigen::Vector3d::Zero();  // specific force, m/s^2
  std::optional<Eigen::Matrix3d> gyro_covariance;   // rad^2/s^2
  std::optional<Eigen::Matrix3d> accel_covariance;  // m^2/s^4
};

PoseInput toPose(const obscal_lcm::pose_with_covariance_t& message);
PositionInput toPosition(const obscal_lcm::position_with_covariance_t& message);
ImuInput toImu(const obscal_lcm::imu_with_covariance_t& message);

// The inverse direction, for publishers (tests, benchmark, user code).
obscal_lcm::pose_with_covariance_t toMessage(Timestamp t_ns, const SE3& T, const Matrix6d* covariance = nullptr);
obscal_lcm::position_with_covariance_t toMessage(Timestamp t_ns, const Eigen::Vector3d& r,
                                                 const Eigen::Matrix3d* covariance = nullptr);
// Throws InvalidArgument if exactly one of the two covariances is given.
obscal_lcm::imu_with_covariance_t toMessage(const ImuInput& reading);

// Fills everything of the status except the counts, stamps and sequence (the live node's).
obscal_lcm::calibration_status_t toStatusMessage(const CalibrationEstimate& estimate);

}  // namespace obscal::lcm_bridge
