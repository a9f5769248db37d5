#include "obscal/io/stream_input.h"

#include <sstream>

#include "obscal/core/errors.h"
#include "obscal/io/input_error.h"
#ifdef OBSCAL_WITH_ROS
#include "obscal/io/bag_reader.h"
#endif

namespace obscal::io {
namespace {

#ifdef OBSCAL_WITH_ROS
bool isPositionTopic(const std::string& bag, const std::string& topic) {
  for (const BagTopicInfo& t : listBagTopics(bag)) {
    if (t.name == topic) return isPositionTopicType(t.type);
  }
  return false;  // absent: readBagPoses reports it with the list of topics
}

std::string enuOriginText(const GeodeticPoint& origin) {
  std::ostringstream text;
  text.precision(10);
  text << origin.latitude_deg << " " << origin.longitude_deg << " " << origin.altitude_m;
  return text.str();
}

void loadFromBag(const StreamRequest& request, LoadedStream& out) {
  BagReadOptions options;
  options.use_record_time = request.use_record_time;
  options.read = request.read;
  options.parent_frame = request.parent_frame;
  options.child_frame = request.child_frame;
  out.summary.source = request.bag + " [" + request.topic + "]";
  if (request.accept_positions && isPositionTopic(request.bag, request.topic)) {
    const BagPositionStream stream = readBagPositions(request.bag, request.topic, options, &out.summary.report);
    out.summary.skipped_no_fix = stream.skipped_no_fix;
    for (const BagPosition& p : stream.positions) {
      out.positions.push_back(p.position);
      out.position_covariances.push_back(p.has_covariance ? std::optional<Eigen::Matrix3d>(p.covariance) : std::nullopt);
    }
    if (stream.enu_origin) out.enu_origin = enuOriginText(*stream.enu_origin);
  } else {
    for (const BagPose& p : readBagPoses(request.bag, request.topic, options, &out.summary.report)) {
      out.poses.push_back(p.pose);
      out.pose_covariances.push_back(p.has_covariance ? std::optional<Matrix6d>(p.covariance) : std::nullopt);
    }
  }
}

void loadImuFromBag(const ImuStreamRequest& request, LoadedImuStream& out) {
  BagReadOptions options;
  options.use_record_time = request.use_record_time;
  options.read = request.read;
  out.summary.source = request.bag + " [" + request.topic + "]";
  out.readings = readBagImu(request.bag, request.topic, options, &out.summary.report);
}
#else
[[noreturn]] void throwNoRos() {
  throw InvalidArgument("--bag: this build of obscal has no ROS support (configure with -DOBSCAL_WITH_ROS=ON)");
}
#endif

void loadFromFile(const StreamRequest& request, LoadedStream& out) {
  out.summary.source = request.file;
  if (request.file_holds_positions) {
    out.positions = readPositionFile(request.file, PositionFileFormat::kAuto, request.read, &out.summary.report);
    out.position_covariances.resize(out.positions.size());
  } else {
    out.poses = readPoseFile(request.file, parsePoseFileFormat(request.format), request.read, &out.summary.report);
    out.pose_covariances.resize(out.poses.size());
  }
}

template <typename Samples>
void setSpan(StreamSummary& s, const Samples& samples) {
  if (samples.empty()) throw InputError(s.source, 0, "the " + s.role + " stream has no usable samples");
  s.first_ns = samples.front().t_ns;
  s.last_ns = samples.back().t_ns;
}

}  // namespace

StreamRequest poseFileRequest(const std::string& role, const std::string& path, const std::string& format) {
  StreamRequest r;
  r.role = role;
  r.file = path;
  r.format = format;
  return r;
}

StreamRequest positionFileRequest(const std::string& role, const std::string& path) {
  StreamRequest r = poseFileRequest(role, path, "auto");
  r.file_holds_positions = true;
  return r;
}

StreamRequest bagTopicRequest(const std::string& role, const std::string& bag, const std::string& topic,
                              const std::string& parent_frame, const std::string& child_frame) {
  StreamRequest r;
  r.role = role;
  r.bag = bag;
  r.topic = topic;
  r.parent_frame = parent_frame;
  r.child_frame = child_frame;
  return r;
}

LoadedStream loadStream(const StreamRequest& request) {
  LoadedStream out;
  out.summary.role = request.role;
  if (!request.bag.empty()) {
#ifdef OBSCAL_WITH_ROS
    loadFromBag(request, out);
#else
    throwNoRos();
#endif
  } else {
    loadFromFile(request, out);
  }
  if (out.holdsPositions()) {
    setSpan(out.summary, out.positions);
  } else {
    setSpan(out.summary, out.poses);
  }
  return out;
}

ImuStreamRequest imuFileRequest(const std::string& path) {
  ImuStreamRequest r;
  r.file = path;
  return r;
}

ImuStreamRequest imuBagTopicRequest(const std::string& bag, const std::string& topic) {
  ImuStreamRequest r;
  r.bag = bag;
  r.topic = topic;
  return r;
}

LoadedImuStream loadImuStream(const ImuStreamRequest& request) {
  if (request.file.empty() == request.bag.empty()) {
    throw InvalidArgument("an IMU stream is read from a file or from a bag topic, exactly one of them");
  }
  LoadedImuStream out;
  out.summary.role = "imu";
  if (!request.bag.empty()) {
#ifdef OBSCAL_WITH_ROS
    loadImuFromBag(request, out);
#else
    throwNoRos();
#endif
  } else {
    out.summary.source = request.file;
    out.readings = readImuFile(request.file, request.read, &out.summary.report);
  }
  setSpan(out.summary, out.readings);
  return out;
}

}  // namespace obscal::io
