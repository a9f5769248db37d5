#include "input_streams.h"

#include <algorithm>
#include <sstream>

#ifdef OBSCAL_HAVE_ROS
#include "obscal/io/bag_reader.h"
#endif
#include "obscal/core/errors.h"

namespace obscal::tools {
namespace {

io::ReadOptions readOptions(const CalibrateConfig& c) {
  io::ReadOptions o;
  o.skip_invalid_lines = c.skip_invalid;
  return o;
}

template <typename Samples, typename StampOf>
void summarise(StreamSummary& s, const Samples& samples, StampOf stampOf) {
  if (samples.empty()) throw io::InputError(s.source, 0, "the " + s.role + " stream has no usable samples");
  s.first_ns = stampOf(samples.front());
  s.last_ns = stampOf(samples.back());
}

#ifdef OBSCAL_HAVE_ROS
bool isPositionTopic(const std::string& bag, const std::string& topic) {
  for (const io::BagTopicInfo& t : io::listBagTopics(bag)) {
    if (t.name == topic) return t.type == "sensor_msgs/NavSatFix" || t.type == "geometry_msgs/PointStamped";
  }
  return false;  // absent: readBagPoses reports it with the list of topics
}

void loadFromBag(const CalibrateConfig& c, LoadedInput& in) {
  io::BagReadOptions options;
  options.use_record_time = c.use_record_time;
  options.read = readOptions(c);
  options.parent_frame = c.local_parent_frame;
  options.child_frame = c.local_child_frame;
  in.local_summary.source = c.bag + " [" + c.local_topic + "]";
  in.local = io::posesOf(io::readBagPoses(c.bag, c.local_topic, options, &in.local_summary.report));

  in.global_summary.source = c.bag + " [" + c.global_topic + "]";
  options.parent_frame = c.global_parent_frame;
  options.child_frame = c.global_child_frame;
  in.position_sensor = isPositionTopic(c.bag, c.global_topic);
  if (in.position_sensor) {
    const io::BagPositionStream stream = io::readBagPositions(c.bag, c.global_topic, options, &in.global_summary.report);
    in.global_summary.skipped_no_fix = stream.skipped_no_fix;
    for (const io::BagPosition& p : stream.positions) {
      in.global_positions.push_back(p.position);
      in.global_position_covariances.push_back(p.has_covariance ? std::optional<Eigen::Matrix3d>(p.covariance) : std::nullopt);
    }
    if (stream.enu_origin) {
      std::ostringstream origin;
      origin.precision(10);
      origin << stream.enu_origin->latitude_deg << " " << stream.enu_origin->longitude_deg << " "
             << stream.enu_origin->altitude_m;
      in.enu_origin = origin.str();
    }
  } else {
    for (const io::BagPose& p : io::readBagPoses(c.bag, c.global_topic, options, &in.global_summary.report)) {
      in.global_poses.push_back(p.pose);
      in.global_pose_covariances.push_back(p.has_covariance ? std::optional<Matrix6d>(p.covariance) : std::nullopt);
    }
  }
}
#endif

}  // namespace

LoadedInput loadInput(const CalibrateConfig& c) {
  LoadedInput in;
  in.local_summary.role = "local";
  in.global_summary.role = "global";
  if (!c.bag.empty()) {
#ifdef OBSCAL_HAVE_ROS
    loadFromBag(c, in);
#else
    throw InvalidArgument("--bag: this build of obscal has no ROS support (configure with -DOBSCAL_WITH_ROS=ON)");
#endif
  } else {
    in.local_summary.source = c.local_file;
    in.local = io::readPoseFile(c.local_file, io::parsePoseFileFormat(c.local_format), readOptions(c),
                                &in.local_summary.report);
    in.position_sensor = !c.global_position_file.empty();
    if (in.position_sensor) {
      in.global_summary.source = c.global_position_file;
      in.global_positions = io::readPositionFile(c.global_position_file, io::PositionFileFormat::kAuto, readOptions(c),
                                                 &in.global_summary.report);
      in.global_position_covariances.resize(in.global_positions.size());
    } else {
      in.global_summary.source = c.global_file;
      in.global_poses = io::readPoseFile(c.global_file, io::parsePoseFileFormat(c.global_format), readOptions(c),
                                         &in.global_summary.report);
      in.global_pose_covariances.resize(in.global_poses.size());
    }
  }
  summarise(in.local_summary, in.local, [](const StampedPose& p) { return p.t_ns; });
  if (in.position_sensor) {
    summarise(in.global_summary, in.global_positions, [](const StampedPosition& p) { return p.t_ns; });
  } else {
    summarise(in.global_summary, in.global_poses, [](const StampedPose& p) { return p.t_ns; });
  }
  return in;
}

void checkOverlap(const LoadedInput& in, double min_s, double max_s) {
  // Body time of the global stream, t_c + tau, must meet the local span for some tau in the range.
  // Saturating: stamps are plausible (readers) and offsets bounded (validate), but stay safe anyway.
  const Timestamp global_begin = saturatingAdd(in.global_summary.first_ns, fromSeconds(min_s));
  const Timestamp global_end = saturatingAdd(in.global_summary.last_ns, fromSeconds(max_s));
  if (global_end < in.local_summary.first_ns || global_begin > in.local_summary.last_ns) {
    std::ostringstream msg;
    msg.precision(3);
    msg << std::fixed << "the streams do not overlap in time: local spans [" << toSeconds(in.local_summary.first_ns)
        << ", " << toSeconds(in.local_summary.last_ns) << "] s, global spans [" << toSeconds(in.global_summary.first_ns)
        << ", " << toSeconds(in.global_summary.last_ns) << "] s, and the time-offset search covers [" << min_s << ", "
        << max_s << "] s (use --time-offset-search or --wide-time-offset-search if the clocks differ)";
    throw io::InputError(in.local_summary.source + " / " + in.global_summary.source, 0, msg.str());
  }
}

}  // namespace obscal::tools
