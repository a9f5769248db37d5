// io::sampleOf, the one type dispatch of the bag reader and the ROS node, on single messages with a
// known meaning, through a container like theirs (a type name and instantiate<M>()).
#include "obscal/io/ros_message_sample.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <type_traits>

#include <boost/make_shared.hpp>
#include <gtest/gtest.h>

namespace obscal::io {
namespace {

// Holds one message as rosbag::MessageInstance and topic_tools::ShapeShifter do: a type name and
// instantiate<M>(), which gives the message for its own type (and here throws for any other, which
// sampleOf, dispatching on the name, must never ask for).
template <typename Held>
struct HeldMessage {
  std::string type;
  Held message;
  std::string getDataType() const { return type; }
  template <typename M>
  boost::shared_ptr<M> instantiate() const {
    if constexpr (std::is_same_v<M, Held>) {
      return boost::make_shared<M>(message);
    } else {
      throw std::logic_error("instantiate: the held message is a " + type);
    }
  }
};

template <typename Held>
RosSample sample(const std::string& type, const Held& message, NavSatFixToEnu& enu) {
  return sampleOf(HeldMessage<Held>{type, message}, enu);
}

geometry_msgs::Pose pose(double x, double y, double z, double qx, double qy, double qz, double qw) {
  geometry_msgs::Pose p;
  p.position.x = x;
  p.position.y = y;
  p.position.z = z;
  p.orientation.x = qx;
  p.orientation.y = qy;
  p.orientation.z = qz;
  p.orientation.w = qw;
  return p;
}

TEST(RosMessageSampleTest, PoseWithCovarianceMovesRotationFirst) {
  geometry_msgs::PoseWithCovarianceStamped m;
  m.header.stamp = ros::Time(12, 5);
  const double s = std::sqrt(0.5);
  m.pose.pose = pose(1.0, 2.0, 3.0, 0.0, 0.0, s, s);  // 90 deg about z
  for (int i = 0; i < 6; ++i) m.pose.covariance[static_cast<std::size_t>(7 * i)] = i + 1.0;  // x y z rx ry rz
  NavSatFixToEnu enu;
  const RosSample r = sample("geometry_msgs/PoseWithCovarianceStamped", m, enu);
  ASSERT_EQ(r.kind, RosSample::Kind::kPose);
  EXPECT_EQ(r.header_stamp, m.header.stamp);
  EXPECT_TRUE(r.T.translation().isApprox(Eigen::Vector3d(1.0, 2.0, 3.0)));
  EXPECT_TRUE(r.T.rotation().act(Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
  ASSERT_TRUE(r.pose_covariance.has_value());
  Eigen::Matrix<double, 6, 1> expected;
  expected << 4.0, 5.0, 6.0, 1.0, 2.0, 3.0;  // (rotation, position)
  EXPECT_TRUE(r.pose_covariance->diagonal().isApprox(expected));
}

TEST(RosMessageSampleTest, NonUnitQuaternionIsInvalidWithItsReason) {
  geometry_msgs::PoseStamped m;
  m.pose = pose(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 2.0);
  NavSatFixToEnu enu;
  const RosSample r = sample("geometry_msgs/PoseStamped", m, enu);
  EXPECT_EQ(r.kind, RosSample::Kind::kInvalid);
  EXPECT_NE(r.why.find("not unit"), std::string::npos) << r.why;
}

TEST(RosMessageSampleTest, OdometryKeepsOnlyAFiniteTwistAndNoZeroCovariance) {
  nav_msgs::Odometry m;
  m.pose.pose = pose(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0);
  m.twist.twist.angular.z = 0.5;
  m.twist.twist.linear.x = 2.0;
  NavSatFixToEnu enu;
  const RosSample r = sample("nav_msgs/Odometry", m, enu);
  ASSERT_EQ(r.kind, RosSample::Kind::kPose);
  EXPECT_FALSE(r.pose_covariance.has_value());  // all zero, as many drivers send: absent
  ASSERT_TRUE(r.twist.has_value());
  EXPECT_EQ(r.twist->omega_ba_b, Eigen::Vector3d(0.0, 0.0, 0.5));
  EXPECT_EQ(r.twist->v_ba_b, Eigen::Vector3d(2.0, 0.0, 0.0));
  m.twist.twist.linear.y = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(sample("nav_msgs/Odometry", m, enu).twist.has_value());
}

TEST(RosMessageSampleTest, NavSatFixWithoutFixIsSkippedAndTheFirstFixIsTheOrigin) {
  sensor_msgs::NavSatFix fix;
  fix.latitude = 48.0;
  fix.longitude = 11.0;
  fix.altitude = 500.0;
  fix.status.status = sensor_msgs::NavSatStatus::STATUS_NO_FIX;
  NavSatFixToEnu enu;
  EXPECT_EQ(sample("sensor_msgs/NavSatFix", fix, enu).kind, RosSample::Kind::kNoFix);
  EXPECT_FALSE(enu.origin().has_value());

  fix.status.status = sensor_msgs::NavSatStatus::STATUS_FIX;
  const RosSample first = sample("sensor_msgs/NavSatFix", fix, enu);
  ASSERT_EQ(first.kind, RosSample::Kind::kPosition);
  EXPECT_LT(first.r.norm(), 1e-6);
  fix.latitude += 1e-3;  // 1/1000 degree north: about 111 m
  const RosSample north = sample("sensor_msgs/NavSatFix", fix, enu);
  ASSERT_EQ(north.kind, RosSample::Kind::kPosition);
  EXPECT_NEAR(north.r.y(), 111.2, 0.5);
  EXPECT_NEAR(north.r.x(), 0.0, 1e-6);

  fix.latitude = 91.0;
  EXPECT_EQ(sample("sensor_msgs/NavSatFix", fix, enu).kind, RosSample::Kind::kInvalid);
}

TEST(RosMessageSampleTest, PointStampedMustBeFinite) {
  geometry_msgs::PointStamped p;
  p.point.x = 1.5;
  NavSatFixToEnu enu;
  const RosSample ok = sample("geometry_msgs/PointStamped", p, enu);
  ASSERT_EQ(ok.kind, RosSample::Kind::kPosition);
  EXPECT_EQ(ok.r, Eigen::Vector3d(1.5, 0.0, 0.0));
  p.point.z = std::numeric_limits<double>::infinity();
  const RosSample bad = sample("geometry_msgs/PointStamped", p, enu);
  EXPECT_EQ(bad.kind, RosSample::Kind::kInvalid);
  EXPECT_EQ(bad.why, "point is not finite");
}

// rosbag::MessageInstance gives null for a message of another definition of its type (md5sum).
struct OtherDefinitionMessage {
  std::string type;
  std::string getDataType() const { return type; }
  template <typename M>
  boost::shared_ptr<M> instantiate() const {
    return nullptr;
  }
};

TEST(RosMessageSampleTest, AnotherDefinitionOfTheTypeIsInvalidWithTheReason) {
  for (const std::string& type : {std::string("nav_msgs/Odometry"), std::string("geometry_msgs/PoseStamped"),
                                  std::string("geometry_msgs/PoseWithCovarianceStamped"),
                                  std::string("geometry_msgs/TransformStamped"), std::string("sensor_msgs/NavSatFix"),
                                  std::string("geometry_msgs/PointStamped")}) {
    NavSatFixToEnu enu;
    const RosSample r = sampleOf(OtherDefinitionMessage{type}, enu);
    EXPECT_EQ(r.kind, RosSample::Kind::kInvalid) << type;
    EXPECT_EQ(r.why, otherDefinition(type)) << type;
    EXPECT_NE(r.why.find("md5sum"), std::string::npos) << r.why;
  }
}

TEST(RosMessageSampleTest, TypeListsAndAnUnsupportedType) {
  EXPECT_TRUE(isPositionMessageType("sensor_msgs/NavSatFix"));
  EXPECT_FALSE(isPositionMessageType(kTfMessageType));
  EXPECT_EQ(typeList(positionMessageTypes()), "sensor_msgs/NavSatFix, geometry_msgs/PointStamped");
  geometry_msgs::PoseStamped m;
  NavSatFixToEnu enu;
  EXPECT_THROW(sample("sensor_msgs/Imu", m, enu), InvalidArgument);
}

}  // namespace
}  // namespace obscal::io
