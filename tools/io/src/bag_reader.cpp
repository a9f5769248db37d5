#include "obscal/io/bag_reader.h"

#include <algorithm>
#include <memory>
#include <sstream>

#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/Imu.h>
#include <tf2_msgs/TFMessage.h>

#include "obscal/io/ros_message_sample.h"
#include "obscal/io/tf_chain_sampler.h"
#include "bag_topics.h"
#include "sample_sequence.h"

namespace obscal::io {
namespace {

using detail::checkTopic;
using detail::openBag;
using detail::topicsOf;

const std::vector<std::string> kImuTypes = {"sensor_msgs/Imu"};

Timestamp stampOf(const ros::Time& header_stamp, const rosbag::MessageInstance& m, bool use_record_time) {
  return static_cast<Timestamp>(use_record_time ? m.getTime().toNSec() : header_stamp.toNSec());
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

// Visits the samples of a pose or position topic (one sampleOf a message): counts every message in
// report.data_lines, rejects the invalid ones naming the message (rejectLine), and passes the others,
// no-fix NavSatFix messages included, to `use(sample, t_ns)`.
template <typename Use>
void forEachSample(const std::string& path, rosbag::Bag& bag, const std::string& topic, const BagReadOptions& options,
                   NavSatFixToEnu& enu, ReadReport& report, Use use) {
  const std::string source = path + " [" + topic + "]";
  std::size_t index = 0;
  forEachMessage(path, bag, {topic}, [&](const rosbag::MessageInstance& m) {
    ++index;
    ++report.data_lines;
    const RosSample s = sampleOf(m, enu);
    if (s.kind == RosSample::Kind::kInvalid) {
      detail::rejectLine(source, 0, "message " + std::to_string(index) + ": " + s.why, options.read, report);
      return;
    }
    use(s, stampOf(s.header_stamp, m, options.use_record_time));
  });
}

// The poses of the frame pair at every stamp of the topic's dynamic transforms (TfChainSampler over
// the whole recording; /tf_static joins the chain when the bag has it).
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
  TfChainSampler chain(options.parent_frame, options.child_frame, std::max(10.0, span.toSec() + 1.0));
  forEachMessage(path, bag, wanted, [&](const rosbag::MessageInstance& m) {
    const auto msg = messageAs<tf2_msgs::TFMessage>(m);
    if (!msg) throw InputError(path + " [" + m.getTopic() + "]", 0, otherDefinition(kTfMessageType));
    if (m.getTopic() == "/tf_static") {
      chain.addStatic(*msg);
    } else {
      chain.insert(*msg);
    }
  });
  std::vector<BagPose> poses;
  for (const auto& [t_ns, T] : chain.finish()) {
    BagPose out;
    out.pose = {t_ns, T};
    poses.push_back(out);
  }
  report.data_lines = poses.size();  // stamps of other dynamic frames, not on the chain, are not samples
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

bool isPositionTopicType(const std::string& message_type) { return isPositionMessageType(message_type); }

std::vector<StampedPose> posesOf(const std::vector<BagPose>& poses) {
  std::vector<StampedPose> out;
  out.reserve(poses.size());
  for (const BagPose& p : poses) out.push_back(p.pose);
  return out;
}

std::vector<BagPose> readBagPoses(const std::string& bag_path, const std::string& topic, const BagReadOptions& options,
                                  ReadReport* report_out) {
  const auto bag = openBag(bag_path);
  const std::string type = checkTopic(bag_path, *bag, topic, poseMessageTypes(), "pose");
  const std::string source = bag_path + " [" + topic + "]";
  ReadReport report;
  report.source = source;
  report.format = type;
  std::vector<BagPose> poses;
  if (type == kTfMessageType) {
    poses = readTfPoses(bag_path, *bag, topic, options, report);
  } else {
    NavSatFixToEnu no_positions;  // a pose topic (its type checked above) carries no fixes
    forEachSample(bag_path, *bag, topic, options, no_positions, report, [&](const RosSample& s, Timestamp t_ns) {
      BagPose out;
      out.pose = {t_ns, s.T};
      out.has_covariance = s.pose_covariance.has_value();
      if (s.pose_covariance) out.covariance = *s.pose_covariance;
      out.has_twist = s.twist.has_value();
      if (s.twist) out.twist = *s.twist;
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
  const std::string type = checkTopic(bag_path, *bag, topic, positionMessageTypes(), "position");
  const std::string source = bag_path + " [" + topic + "]";
  ReadReport report;
  report.source = source;
  report.format = type;
  BagPositionStream stream;
  NavSatFixToEnu enu(options.enu_origin);
  forEachSample(bag_path, *bag, topic, options, enu, report, [&](const RosSample& s, Timestamp t_ns) {
    if (s.kind == RosSample::Kind::kNoFix) {
      ++stream.skipped_no_fix;
      --report.data_lines;
      return;
    }
    BagPosition out;
    out.position = {t_ns, s.r};
    out.has_covariance = s.position_covariance.has_value();
    if (s.position_covariance) out.covariance = *s.position_covariance;
    stream.positions.push_back(out);
  });
  stream.enu_origin = enu.origin();  // the first valid fix's, unless given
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
    const auto imu = messageAs<sensor_msgs::Imu>(m);
    ++index;
    ++report.data_lines;
    if (!imu) {
      detail::rejectLine(source, 0, "message " + std::to_string(index) + ": " + otherDefinition(m.getDataType()),
                         options.read, report);
      return;
    }
    const ImuReading r = imuReadingOf(*imu, stampOf(imu->header.stamp, m, options.use_record_time));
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
