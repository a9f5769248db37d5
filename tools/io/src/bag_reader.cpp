#include "obscal/io/bag_reader.h"

#include <algorithm>
#include <map>
#include <cmath>
#include <memory>
#include <sstream>

#include <geometry_msgs/PointStamped.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/NavSatFix.h>
#include <tf2/buffer_core.h>
#include <tf2/exceptions.h>
#include <tf2_msgs/TFMessage.h>

#include "obscal/io/bag_validation.h"
#include "obscal/io/ros_message_conversion.h"
#include "sample_sequence.h"

namespace obscal::io {
namespace {

const std::vector<std::string> kPoseTypes = {"nav_msgs/Odometry", "geometry_msgs/PoseStamped",
                                             "geometry_msgs/PoseWithCovarianceStamped",
                                             "geometry_msgs/TransformStamped", "tf2_msgs/TFMessage"};
const std::vector<std::string> kPositionTypes = {"sensor_msgs/NavSatFix", "geometry_msgs/PointStamped"};
const std::vector<std::string> kImuTypes = {"sensor_msgs/Imu"};

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

// Opens a bag, translating rosbag's exceptions into InputError.
std::unique_ptr<rosbag::Bag> openBag(const std::string& path) {
  validateBagStructure(path);  // librosbag trusts its input: refuse a corrupted file first
  auto bag = std::make_unique<rosbag::Bag>();
  try {
    bag->open(path, rosbag::bagmode::Read);
  } catch (const std::exception& e) {
    throw InputError(path, 0, std::string("cannot open as a ROS 1 bag (missing, unreadable, not a bag, or corrupted): ") + e.what());
  }
  return bag;
}

std::vector<BagTopicInfo> topicsOf(const std::string& path, rosbag::Bag& bag) {
  std::vector<BagTopicInfo> topics;
  try {
    rosbag::View view(bag);
    for (const rosbag::ConnectionInfo* c : view.getConnections()) {
      auto it = std::find_if(topics.begin(), topics.end(), [&](const BagTopicInfo& t) { return t.name == c->topic; });
      if (it == topics.end()) topics.push_back({c->topic, c->datatype, 0});
    }
    for (BagTopicInfo& t : topics) t.messages = rosbag::View(bag, rosbag::TopicQuery(t.name)).size();
  } catch (const std::exception& e) {
    throw InputError(path, 0, std::string("the bag is truncated or corrupted: ") + e.what());
  }
  std::sort(topics.begin(), topics.end(), [](const BagTopicInfo& a, const BagTopicInfo& b) { return a.name < b.name; });
  return topics;
}

// Checks that `topic` exists with one of `supported` types and has messages; returns its type.
std::string checkTopic(const std::string& path, rosbag::Bag& bag, const std::string& topic,
                       const std::vector<std::string>& supported, const char* what) {
  const std::vector<BagTopicInfo> topics = topicsOf(path, bag);
  const auto it = std::find_if(topics.begin(), topics.end(), [&](const BagTopicInfo& t) { return t.name == topic; });
  if (it == topics.end()) {
    std::ostringstream msg;
    msg << "topic '" << topic << "' is not in the bag; topics present:";
    for (const BagTopicInfo& t : topics) msg << "\n  " << t.name << " (" << t.type << ", " << t.messages << " messages)";
    if (topics.empty()) msg << " none";
    throw InputError(path, 0, msg.str());
  }
  if (std::find(supported.begin(), supported.end(), it->type) == supported.end()) {
    throw InputError(path, 0, "topic '" + topic + "' has type " + it->type + ", which is not a supported " + what +
                                  " type (supported: " + joined(supported) + ")");
  }
  if (it->messages == 0) throw InputError(path, 0, "topic '" + topic + "' has no messages");
  return it->type;
}

Timestamp stampOf(const ros::Time& header_stamp, const rosbag::MessageInstance& m, bool use_record_time) {
  return static_cast<Timestamp>(use_record_time ? m.getTime().toNSec() : header_stamp.toNSec());
}

template <typename Msg>
std::optional<SE3> poseFromMsg(const Msg& pose, std::string& why) {
  return poseFromRos(pose, why);
}

std::optional<SE3> poseFromTransform(const geometry_msgs::Transform& t, std::string& why) {
  return poseFromRos(t, why);
}

void setPoseCovariance(const boost::array<double, 36>& ros, BagPose& out) {
  const auto covariance = poseCovarianceFromRos(ros);
  out.has_covariance = covariance.has_value();
  if (covariance) out.covariance = *covariance;
}

void setPositionCovariance(const std::optional<Eigen::Matrix3d>& covariance, BagPosition& out) {
  out.has_covariance = covariance.has_value();
  if (covariance) out.covariance = *covariance;
}

// Runs `visit` on every message of the topic, turning rosbag read failures into InputError.
template <typename Visit>
void forEachMessage(const std::string& path, rosbag::Bag& bag, const std::vector<std::string>& topics, Visit visit) {
  try {
    rosbag::View view(bag, rosbag::TopicQuery(topics));
    for (const rosbag::MessageInstance& m : view) visit(m);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(path, 0, std::string("the bag is truncated or corrupted: ") + e.what());
  }
}

std::vector<BagPose> readTfPoses(const std::string& path, rosbag::Bag& bag, const std::string& topic,
                                 const BagReadOptions& options, ReadReport& report) {
  const std::string source = path + " [" + topic + "]";
  if (options.parent_frame.empty() || options.child_frame.empty()) {
    throw InputError(source, 0, "a tf2_msgs/TFMessage topic needs a parent and a child frame");
  }
  const std::vector<BagTopicInfo> topics = topicsOf(path, bag);
  std::vector<std::string> wanted = {topic};
  if (topic != "/tf_static" &&
      std::any_of(topics.begin(), topics.end(), [](const BagTopicInfo& t) { return t.name == "/tf_static"; })) {
    wanted.push_back("/tf_static");
  }
  rosbag::View all(bag);
  const ros::Duration span = all.getEndTime() - all.getBeginTime();
  tf2::BufferCore buffer(ros::Duration(std::max(10.0, span.toSec() + 1.0)));
  std::map<Timestamp, ros::Time> ros_stamps;
  forEachMessage(path, bag, wanted, [&](const rosbag::MessageInstance& m) {
    const auto msg = m.instantiate<tf2_msgs::TFMessage>();
    if (!msg) return;
    const bool is_static = m.getTopic() == "/tf_static";
    for (const geometry_msgs::TransformStamped& t : msg->transforms) {
      buffer.setTransform(t, "bag", is_static);
      if (!is_static) ros_stamps[static_cast<Timestamp>(t.header.stamp.toNSec())] = t.header.stamp;
    }
  });
  std::vector<BagPose> poses;
  for (const auto& [t_ns, stamp] : ros_stamps) {
    ++report.data_lines;
    try {
      const geometry_msgs::TransformStamped t = buffer.lookupTransform(options.parent_frame, options.child_frame, stamp);
      std::string why;
      if (auto T = poseFromTransform(t.transform, why)) {
        BagPose out;
        out.pose = {t_ns, *T};
        poses.push_back(out);
      } else {
        detail::rejectLine(source, 0, why, options.read, report);
      }
    } catch (const tf2::TransformException&) {
      // Stamps of other dynamic frames that are not on the parent-child chain: not a sample.
      --report.data_lines;
    }
  }
  if (poses.empty()) {
    throw InputError(source, 0, "no transform from '" + options.parent_frame + "' to '" + options.child_frame +
                                    "' at any stamp of the dynamic transforms in the topic");
  }
  return poses;
}

}  // namespace

std::vector<BagTopicInfo> listBagTopics(const std::string& bag_path) {
  const auto bag = openBag(bag_path);
  return topicsOf(bag_path, *bag);
}

std::vector<StampedPose> posesOf(const std::vector<BagPose>& poses) {
  std::vector<StampedPose> out;
  out.reserve(poses.size());
  for (const BagPose& p : poses) out.push_back(p.pose);
  return out;
}

std::vector<BagPose> readBagPoses(const std::string& bag_path, const std::string& topic, const BagReadOptions& options,
                                  ReadReport* report_out) {
  const auto bag = openBag(bag_path);
  const std::string type = checkTopic(bag_path, *bag, topic, kPoseTypes, "pose");
  const std::string source = bag_path + " [" + topic + "]";
  ReadReport report;
  report.source = source;
  report.format = type;
  std::vector<BagPose> poses;
  if (type == "tf2_msgs/TFMessage") {
    poses = readTfPoses(bag_path, *bag, topic, options, report);
  } else {
    std::size_t index = 0;
    forEachMessage(bag_path, *bag, {topic}, [&](const rosbag::MessageInstance& m) {
      ++index;
      ++report.data_lines;
      BagPose out;
      std::string why;
      std::optional<SE3> T;
      if (const auto odom = m.instantiate<nav_msgs::Odometry>()) {
        T = poseFromMsg(odom->pose.pose, why);
        out.pose.t_ns = stampOf(odom->header.stamp, m, options.use_record_time);
        setPoseCovariance(odom->pose.covariance, out);
        const auto& tw = odom->twist.twist;
        out.twist.omega_ba_b = Eigen::Vector3d(tw.angular.x, tw.angular.y, tw.angular.z);
        out.twist.v_ba_b = Eigen::Vector3d(tw.linear.x, tw.linear.y, tw.linear.z);
        out.has_twist = out.twist.omega_ba_b.allFinite() && out.twist.v_ba_b.allFinite();
      } else if (const auto ps = m.instantiate<geometry_msgs::PoseStamped>()) {
        T = poseFromMsg(ps->pose, why);
        out.pose.t_ns = stampOf(ps->header.stamp, m, options.use_record_time);
      } else if (const auto pc = m.instantiate<geometry_msgs::PoseWithCovarianceStamped>()) {
        T = poseFromMsg(pc->pose.pose, why);
        out.pose.t_ns = stampOf(pc->header.stamp, m, options.use_record_time);
        setPoseCovariance(pc->pose.covariance, out);
      } else if (const auto ts = m.instantiate<geometry_msgs::TransformStamped>()) {
        T = poseFromTransform(ts->transform, why);
        out.pose.t_ns = stampOf(ts->header.stamp, m, options.use_record_time);
      }
      if (!T) {
        detail::rejectLine(source, 0, "message " + std::to_string(index) + ": " + why, options.read, report);
        return;
      }
      out.pose.T_ab = *T;
      poses.push_back(out);
    });
  }
  detail::finalizeSamples(
      source, poses, options.read, report, [](const BagPose& p) { return p.pose.t_ns; },
      [](const BagPose&, const BagPose&) { return true; });  // drivers repeat stamps: keep the first
  if (report_out) *report_out = report;
  return poses;
}

BagPositionStream readBagPositions(const std::string& bag_path, const std::string& topic, const BagReadOptions& options,
                                   ReadReport* report_out) {
  const auto bag = openBag(bag_path);
  const std::string type = checkTopic(bag_path, *bag, topic, kPositionTypes, "position");
  const std::string source = bag_path + " [" + topic + "]";
  ReadReport report;
  report.source = source;
  report.format = type;
  BagPositionStream stream;
  NavSatFixToEnu enu(options.enu_origin);
  stream.enu_origin = options.enu_origin;
  std::size_t index = 0;
  forEachMessage(bag_path, *bag, {topic}, [&](const rosbag::MessageInstance& m) {
    ++index;
    ++report.data_lines;
    BagPosition out;
    if (const auto fix = m.instantiate<sensor_msgs::NavSatFix>()) {
      std::optional<Eigen::Matrix3d> covariance;
      const NavSatFixToEnu::Outcome outcome = enu.convert(*fix, out.position.r, covariance);
      if (outcome == NavSatFixToEnu::Outcome::kNoFix) {
        ++stream.skipped_no_fix;
        --report.data_lines;
        return;
      }
      if (outcome == NavSatFixToEnu::Outcome::kInvalid) {
        detail::rejectLine(source, 0, "message " + std::to_string(index) + ": latitude/longitude/altitude invalid",
                           options.read, report);
        return;
      }
      stream.enu_origin = enu.origin();
      out.position.t_ns = stampOf(fix->header.stamp, m, options.use_record_time);
      setPositionCovariance(covariance, out);
    } else if (const auto p = m.instantiate<geometry_msgs::PointStamped>()) {
      out.position.r = Eigen::Vector3d(p->point.x, p->point.y, p->point.z);
      out.position.t_ns = stampOf(p->header.stamp, m, options.use_record_time);
      if (!out.position.r.allFinite()) {
        detail::rejectLine(source, 0, "message " + std::to_string(index) + ": point is not finite", options.read, report);
        return;
      }
    }
    stream.positions.push_back(out);
  });
  if (stream.positions.empty() && stream.skipped_no_fix > 0) {
    throw InputError(source, 0, "all " + std::to_string(stream.skipped_no_fix) + " fixes lack a valid status (no fix)");
  }
  detail::finalizeSamples(
      source, stream.positions, options.read, report, [](const BagPosition& p) { return p.position.t_ns; },
      [](const BagPosition&, const BagPosition&) { return true; });
  if (report_out) *report_out = report;
  return stream;
}

std::vector<ImuReading> readBagImu(const std::string& bag_path, const std::string& topic, const BagReadOptions& options,
                                   ReadReport* report_out) {
  const auto bag = openBag(bag_path);
  checkTopic(bag_path, *bag, topic, kImuTypes, "IMU");
  const std::string source = bag_path + " [" + topic + "]";
  ReadReport report;
  report.source = source;
  report.format = "sensor_msgs/Imu";
  std::vector<ImuReading> readings;
  std::size_t index = 0;
  forEachMessage(bag_path, *bag, {topic}, [&](const rosbag::MessageInstance& m) {
    const auto imu = m.instantiate<sensor_msgs::Imu>();
    ++index;
    ++report.data_lines;
    ImuReading r;
    r.t_ns = stampOf(imu->header.stamp, m, options.use_record_time);
    r.gyro = Eigen::Vector3d(imu->angular_velocity.x, imu->angular_velocity.y, imu->angular_velocity.z);
    r.accel = Eigen::Vector3d(imu->linear_acceleration.x, imu->linear_acceleration.y, imu->linear_acceleration.z);
    if (!r.gyro.allFinite() || !r.accel.allFinite()) {
      detail::rejectLine(source, 0, "message " + std::to_string(index) + ": rate or acceleration not finite",
                         options.read, report);
      return;
    }
    readings.push_back(r);
  });
  detail::finalizeSamples(source, readings, options.read, report);
  if (report_out) *report_out = report;
  return readings;
}

}  // namespace obscal::io
