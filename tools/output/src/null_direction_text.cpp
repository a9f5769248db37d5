#include "obscal/output/null_direction_text.h"

#include <cmath>
#include <cstdio>

namespace obscal::output {
namespace {

std::string vec(const Eigen::Vector3d& v) {
  // Components that round to zero print as 0.000, not -0.000.
  const auto clean = [](double x) { return std::abs(x) < 5e-4 ? 0.0 : x; };
  char buf[96];
  std::snprintf(buf, sizeof(buf), "(%.3f, %.3f, %.3f)", clean(v.x()), clean(v.y()), clean(v.z()));
  return buf;
}

// The index of a unit axis e_i.
std::string axisIndex(const Eigen::Vector3d& e) {
  Eigen::Index i = 0;
  e.cwiseAbs().maxCoeff(&i);
  return std::to_string(i);
}

}  // namespace

std::string nullDirectionMeaning(const NullDirection& d) {
  switch (d.kind) {
    case NullDirectionKind::kPositionAlongRotationAxis:
      return "robot position and extrinsic translation shift together along the rotation axis " + vec(d.axis) +
             " (body)";
    case NullDirectionKind::kTimeOffsetAlongBodyTwist:
      return "time offset trades against moving the extrinsic along the constant body twist (rotation about " +
             vec(d.axis) + ", translation along " + vec(d.other) + ")";
    case NullDirectionKind::kRotationAboutScrewAxis:
      return "robot pose and extrinsic rotate against each other about the screw axis through " + vec(d.other) +
             " along " + vec(d.axis) + " (body)";
    case NullDirectionKind::kTimeOffsetAlongVelocityAndRotation:
      return "time offset trades against robot position along the velocity " + vec(d.axis) +
             " and extrinsic rotation about " + vec(d.other);
    case NullDirectionKind::kPositionAlongBodyAxis:
      return "robot position and extrinsic translation shift together along body axis " + vec(d.axis) +
             ": without rotation the lever arm is not seen";
    case NullDirectionKind::kOrientationAboutLineOfTravel:
      return "robot orientation and extrinsic rotation turn opposite ways about the line of travel " + vec(d.axis) +
             " (world)";
    case NullDirectionKind::kTimeOffsetAlongVelocity:
      return "time offset trades against robot position along the velocity " + vec(d.axis);
    case NullDirectionKind::kOrientationAboutRotationAxis:
      return "robot orientation and extrinsic rotation turn opposite ways about the rotation axis " + vec(d.axis) +
             " (body)";
    case NullDirectionKind::kTimeOffsetAboutRotationAxis:
      return "time offset trades against robot orientation about the rotation axis " + vec(d.axis) + " (body)";
    case NullDirectionKind::kTimeOffsetWithoutMotion:
      return "time offset: nothing moves, so no delay is seen";
    case NullDirectionKind::kOrientationAboutBodyAxis:
      return "robot orientation and extrinsic rotation turn opposite ways about body axis " + vec(d.axis);
    case NullDirectionKind::kScenePosition:
      return "global position of the scene (inherent to VINS, no calibration parameter involved)";
    case NullDirectionKind::kSceneYaw:
      return "yaw of the scene about gravity (inherent to VINS, no calibration parameter involved)";
    case NullDirectionKind::kScale:
      return "scale: positions, velocity, landmarks and the extrinsic translation scale together, the accelerometer "
             "bias absorbs the change";
    case NullDirectionKind::kSceneAttitude:
      return "attitude of the scene about world axis " + axisIndex(d.axis) +
             ": at constant attitude the accelerometer bias absorbs the gravity direction";
    case NullDirectionKind::kImuPositionAlongBodyAxis:
      return "IMU position and extrinsic translation shift together along body axis " + axisIndex(d.axis) +
             ": without rotation the lever arm is not seen";
    case NullDirectionKind::kImuPositionAlongRotationAxis:
      return "IMU position and extrinsic translation shift together along the rotation axis (body)";
    case NullDirectionKind::kVerticalTurn:
      return "IMU orientation about the vertical rotation axis trades against the extrinsic rotation about it; the "
             "accelerometer bias absorbs the turned specific force";
    case NullDirectionKind::kGravityTiltAgainstAccelBias:
      return "gravity direction tilted about world axis " + vec(d.axis) +
             ": without rotation the accelerometer bias absorbs it";
    case NullDirectionKind::kAttitudeAgainstExtrinsicRotation:
      return "IMU attitude and extrinsic rotation turn opposite ways about body axis " + axisIndex(d.axis) +
             ": at a constant IMU input the biases absorb the turned readings";
    case NullDirectionKind::kTimeOffsetAtConstantInput:
      return "time offset: the IMU input is constant, so a shift in time is another start state";
    case NullDirectionKind::kGravityTiltAboutRotationAxis:
      return "gravity direction tilted about the horizontal rotation axis " + vec(d.axis) +
             " (world): the accelerometer bias absorbs it";
    case NullDirectionKind::kLeverArmAtConstantRate:
      return "IMU position and extrinsic translation shift together along body axis " + axisIndex(d.axis) +
             ": at a constant rotation rate the accelerometer bias absorbs the changed centripetal acceleration";
    case NullDirectionKind::kTurnAboutRotationAxis:
      return "IMU orientation, extrinsic rotation and gravity turn together about the rotation axis " + vec(d.axis) +
             " (body)";
    case NullDirectionKind::kHeadingDriftAboutSpecificForce:
      return "a gyro bias along the specific force " + vec(d.axis) +
             " (body) turns the IMU about the antenna without changing what either sensor sees";
    case NullDirectionKind::kOdometryWorldYaw:
      return "yaw of the odometry's world about gravity (inherent to odometry, no calibration parameter involved)";
    case NullDirectionKind::kOdometryWorldPosition:
      return "position of the odometry's world along " + vec(d.axis) +
             " (inherent to odometry, no calibration parameter involved)";
  }
  return "";
}

std::string nullDirectionAdvice(const NullDirection& d) {
  switch (d.kind) {
    case NullDirectionKind::kPositionAlongRotationAxis:
    case NullDirectionKind::kImuPositionAlongRotationAxis:
      return "rotate about a second axis";
    case NullDirectionKind::kTimeOffsetAlongBodyTwist:
      return "change speed and turn rate";
    case NullDirectionKind::kRotationAboutScrewAxis:
      return "vary the turn rate relative to the speed, or rotate about a second axis";
    case NullDirectionKind::kTimeOffsetAlongVelocityAndRotation:
    case NullDirectionKind::kTimeOffsetAlongVelocity:
      return "change speed";
    case NullDirectionKind::kPositionAlongBodyAxis:
    case NullDirectionKind::kImuPositionAlongBodyAxis:
      return "rotate, about at least two axes";
    case NullDirectionKind::kOrientationAboutLineOfTravel:
      return "rotate, or leave the line";
    case NullDirectionKind::kOrientationAboutRotationAxis:
      return "translate";
    case NullDirectionKind::kTimeOffsetAboutRotationAxis:
      return "change the rotation rate";
    case NullDirectionKind::kTimeOffsetWithoutMotion:
      return "move";
    case NullDirectionKind::kOrientationAboutBodyAxis:
      return "move: translate and rotate";
    case NullDirectionKind::kScenePosition:
    case NullDirectionKind::kSceneYaw:
      return "none needed";
    case NullDirectionKind::kScale:
      return "change the acceleration: speed up and slow down, turn";
    case NullDirectionKind::kSceneAttitude:
      return "rotate";
    case NullDirectionKind::kVerticalTurn:
      return "change the acceleration, or rotate about a second axis";
    case NullDirectionKind::kGravityTiltAgainstAccelBias:
      return "rotate (tilt the IMU)";
    case NullDirectionKind::kAttitudeAgainstExtrinsicRotation:
    case NullDirectionKind::kTimeOffsetAtConstantInput:
      return "vary the rotation rate and the acceleration";
    case NullDirectionKind::kGravityTiltAboutRotationAxis:
      return "rotate about a second axis";
    case NullDirectionKind::kLeverArmAtConstantRate:
      return "vary the rotation rate";
    case NullDirectionKind::kTurnAboutRotationAxis:
      return "translate across the rotation axis with a varying acceleration";
    case NullDirectionKind::kHeadingDriftAboutSpecificForce:
      return "rotate";
    case NullDirectionKind::kOdometryWorldYaw:
    case NullDirectionKind::kOdometryWorldPosition:
      return "none needed";
  }
  return "";
}

}  // namespace obscal::output
