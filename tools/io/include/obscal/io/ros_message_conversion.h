// Conversions between ROS 1 messages and obscal types, shared by the bag reader (bag_reader.cpp),
// the bag writer of the simulator, the ROS node (tools/ros) and the tests, so that a message means
// the same in a bag and on a live topic. ROS adapter: include
// only from targets built with ROS (it includes ROS message headers); header-only, so that each
// includer uses its own ROS include directories.
//
// Conventions: ROS stores quaternions (x, y, z, w) and pose covariance in the order
// (x, y, z, rot_x, rot_y, rot_z) row-major; obscal's pose covariance is rotation first, so the
// blocks are swapped. A covariance that is not symmetric positive definite (all zero, as many
// drivers send, or non-finite) is reported absent, so the caller substitutes configured noise.
// NavSatFix: fixes with status < STATUS_FIX are "no fix"; valid fixes become east-north-up
// positions with GeographicLib's LocalCartesian around a given origin or the first valid fix.
#pragma once

#include <cmath>
#include <optional>
#include <string>

#include <boost/array.hpp>
#include <Eigen/Core>
#include <GeographicLib/LocalCartesian.hpp>
#include <geometry_msgs/Pose.h>
#include <geometry_msgs/Transform.h>
#include <ros/time.h>
#include <sensor_msgs/NavSatFix.h>

#include "obscal/core/errors.h"
#include "obscal/core/se3.h"
#include "obscal/io/bag_reader.h"  // GeodeticPoint
#include "obscal/io/pose_files.h"  // kQuaternionNormTolerance
#include "obscal/models/global_pose.h"  // validateCovariance

namespace obscal::io {

// obscal -> ROS: a timestamp (ROS 1 stamps are unsigned: throws InvalidArgument for t_ns <= 0),
// a pose and a transform (quaternion x y z w as Eigen and ROS store it).
inline ros::Time rosTime(Timestamp t_ns) {
  if (t_ns <= 0) {
    throw InvalidArgument("stamp " + std::to_string(t_ns) + " ns is not representable in ROS 1 (must be > 0)");
  }
  ros::Time t;
  t.fromNSec(static_cast<std::uint64_t>(t_ns));
  return t;
}

inline geometry_msgs::Pose poseToRos(const SE3& T) {
  geometry_msgs::Pose pose;
  const Eigen::Quaterniond q = T.rotation().quaternion();
  pose.position.x = T.translation().x();
  pose.position.y = T.translation().y();
  pose.position.z = T.translation().z();
  pose.orientation.x = q.x();
  pose.orientation.y = q.y();
  pose.orientation.z = q.z();
  pose.orientation.w = q.w();
  return pose;
}

inline geometry_msgs::Transform transformToRos(const SE3& T) {
  const geometry_msgs::Pose pose = poseToRos(T);
  geometry_msgs::Transform t;
  t.translation.x = pose.position.x;
  t.translation.y = pose.position.y;
  t.translation.z = pose.position.z;
  t.rotation = pose.orientation;
  return t;
}

// Pose from ROS position + quaternion; nullopt (with `why`) when non-finite or not a unit quaternion.
inline std::optional<SE3> poseFromRos(double x, double y, double z, double qx, double qy, double qz, double qw,
                                      std::string& why) {
  const Eigen::Vector3d r(x, y, z);
  const Eigen::Quaterniond q(qw, qx, qy, qz);
  if (!r.allFinite() || !q.coeffs().allFinite()) {
    why = "position or orientation is not finite";
    return std::nullopt;
  }
  if (std::abs(q.norm() - 1.0) > kQuaternionNormTolerance) {
    why = "orientation quaternion is not unit (norm " + std::to_string(q.norm()) + ")";
    return std::nullopt;
  }
  return SE3(SO3::fromQuaternion(q.normalized()), r);
}

inline std::optional<SE3> poseFromRos(const geometry_msgs::Pose& p, std::string& why) {
  return poseFromRos(p.position.x, p.position.y, p.position.z, p.orientation.x, p.orientation.y, p.orientation.z,
                     p.orientation.w, why);
}

inline std::optional<SE3> poseFromRos(const geometry_msgs::Transform& t, std::string& why) {
  return poseFromRos(t.translation.x, t.translation.y, t.translation.z, t.rotation.x, t.rotation.y, t.rotation.z,
                     t.rotation.w, why);
}

// ROS (x, y, z, rx, ry, rz) covariance -> obscal (rotation, position); nullopt if unusable.
inline std::optional<Eigen::Matrix<double, 6, 6>> poseCovarianceFromRos(const boost::array<double, 36>& ros) {
  Eigen::Matrix<double, 6, 6> P;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) P(i, j) = ros[static_cast<std::size_t>(6 * i + j)];
  Eigen::Matrix<double, 6, 6> Q;
  Q << P.bottomRightCorner<3, 3>(), P.bottomLeftCorner<3, 3>(), P.topRightCorner<3, 3>(), P.topLeftCorner<3, 3>();
  try {
    validateCovariance(Q, "pose covariance");
  } catch (const InvalidArgument&) {
    return std::nullopt;
  }
  return Q;
}

inline std::optional<Eigen::Matrix3d> positionCovarianceFromRos(const boost::array<double, 9>& ros) {
  Eigen::Matrix3d P;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) P(i, j) = ros[static_cast<std::size_t>(3 * i + j)];
  try {
    validateCovariance(P, "position covariance");
  } catch (const InvalidArgument&) {
    return std::nullopt;
  }
  return P;
}

// Converts a stream of NavSatFix messages into a local ENU frame; the origin is fixed by the first
// valid fix unless given.
class NavSatFixToEnu {
 public:
  enum class Outcome { kConverted, kNoFix, kInvalid };

  explicit NavSatFixToEnu(std::optional<GeodeticPoint> origin = std::nullopt) {
    if (origin) setOrigin(*origin);
  }

  // On kConverted fills r_enu and covariance (nullopt when the message has none usable).
  Outcome convert(const sensor_msgs::NavSatFix& fix, Eigen::Vector3d& r_enu, std::optional<Eigen::Matrix3d>& covariance) {
    if (fix.status.status < sensor_msgs::NavSatStatus::STATUS_FIX) return Outcome::kNoFix;
    if (!std::isfinite(fix.latitude) || !std::isfinite(fix.longitude) || !std::isfinite(fix.altitude) ||
        std::abs(fix.latitude) > 90.0 || std::abs(fix.longitude) > 180.0) {
      return Outcome::kInvalid;
    }
    if (!origin_) setOrigin(GeodeticPoint{fix.latitude, fix.longitude, fix.altitude});
    enu_.Forward(fix.latitude, fix.longitude, fix.altitude, r_enu.x(), r_enu.y(), r_enu.z());
    covariance = fix.position_covariance_type == sensor_msgs::NavSatFix::COVARIANCE_TYPE_UNKNOWN
                     ? std::nullopt
                     : positionCovarianceFromRos(fix.position_covariance);
    return Outcome::kConverted;
  }

  const std::optional<GeodeticPoint>& origin() const { return origin_; }

 private:
  void setOrigin(const GeodeticPoint& o) {
    origin_ = o;
    enu_.Reset(o.latitude_deg, o.longitude_deg, o.altitude_m);
  }

  std::optional<GeodeticPoint> origin_;
  GeographicLib::LocalCartesian enu_;
};

}  // namespace obscal::io
