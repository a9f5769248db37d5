#include "input_streams.h"

#include <filesystem>
#include <sstream>
#include <utility>

#include "obscal/io/image_folder_source.h"
#include "obscal/io/image_input.h"
#include "obscal/io/input_error.h"

namespace obscal::tools {
namespace {

// --images' IMU: --imu FILE, --imu-topic in the images' bag, or the bagcreater folder's imu0.csv.
io::ImuStreamRequest targetImagesImuRequest(const CalibrateConfig& c) {
  if (!c.imu_file.empty()) return io::imuFileRequest(c.imu_file);
  if (!c.imu_topic.empty()) return io::imuBagTopicRequest(c.images, c.imu_topic);
  io::ReadOptions read;
  read.skip_invalid_lines = c.skip_invalid;
  const std::optional<std::string> file = io::ImageFolderSource(c.images, io::imageFolderCamera(c.image_topic), read).imuFile();
  if (!file) throw io::InputError(c.images, 0, "holds no imu0.csv (Kalibr's folder layout): give --imu FILE");
  return io::imuFileRequest(*file);
}

io::LoadedImuStream loadImu(const CalibrateConfig& c) {
  io::ImuStreamRequest r = targetImages(c)  ? targetImagesImuRequest(c)
                           : c.bag.empty() ? io::imuFileRequest(c.imu_file)
                                           : io::imuBagTopicRequest(c.bag, c.imu_topic);
  r.read.skip_invalid_lines = c.skip_invalid;
  r.use_record_time = c.use_record_time;
  return io::loadImuStream(r);
}

// The camchain entry of --images' camera: --camera; when not given, a folder's camera folder (cam0, or
// the one --image-topic names), for a bag cam0.
std::string cameraName(const CalibrateConfig& c) {
  if (!c.camera.empty()) return c.camera;
  std::error_code error;
  return std::filesystem::is_directory(c.images, error) ? io::imageFolderCamera(c.image_topic) : "cam0";
}

TargetImages loadTargetImages(const CalibrateConfig& c, bool progress) {
  TargetImagesRequest r;
  r.images.path = c.images;
  r.images.topic = c.image_topic;
  r.images.read.skip_invalid_lines = c.skip_invalid;
  r.images.use_record_time = c.use_record_time;
  r.target_file = c.target;
  r.camchain_file = c.camchain;
  r.camera_name = cameraName(c);
  r.cache_path = detectionCachePath(c);
  r.progress = progress;
  return detectTargetImages(r);
}

}  // namespace

LoadedInput loadInput(const CalibrateConfig& c, bool progress) {
  if (targetImages(c)) {
    LoadedInput in;
    in.body = BodySensorKind::kImu;
    in.imu = loadImu(c);  // first: a missing IMU is found before the images are detected
    in.target_images = loadTargetImages(c, progress);
    in.global.summary = in.target_images->summary;
    return in;
  }
  io::StreamRequest local, global;
  if (!c.bag.empty()) {
    local = io::bagTopicRequest("local", c.bag, c.local_topic, c.local_parent_frame, c.local_child_frame);
    global = io::bagTopicRequest("global", c.bag, c.global_topic, c.global_parent_frame, c.global_child_frame);
    global.accept_positions = true;  // NavSatFix and PointStamped topics: a position sensor
  } else {
    local = io::poseFileRequest("local", c.local_file, c.local_format);
    global = c.global_position_file.empty() ? io::poseFileRequest("global", c.global_file, c.global_format)
                                            : io::positionFileRequest("global", c.global_position_file);
  }
  for (io::StreamRequest* r : {&local, &global}) {
    r->read.skip_invalid_lines = c.skip_invalid;
    r->use_record_time = c.use_record_time;
  }
  // One stream after the other, never on two threads: two rosbag::Bag objects opened at once
  // break rosbag's encryptor plugin loader (class_loader is not thread-safe; tried in session 11).
  LoadedInput in;
  if (imuBody(c)) {
    in.body = BodySensorKind::kImu;
    in.imu = loadImu(c);
  } else {
    in.local = io::loadStream(local);
  }
  in.sensor_is_odometry = sensorIsOdometry(c);
  in.global = io::loadStream(in.sensor_is_odometry ? local : global);
  in.sensor = in.global.holdsPositions() ? GlobalSensorKind::kPosition : GlobalSensorKind::kPose;
  return in;
}

void checkOverlap(const LoadedInput& in, double min_s, double max_s) {
  // Body time of the global stream, t_c + tau, must meet the local span for some tau in the range.
  // Saturating: stamps are plausible (readers) and offsets bounded (validate), but stay safe anyway.
  const io::StreamSummary& local = in.bodySummary();
  const io::StreamSummary& global = in.global.summary;
  const Timestamp global_begin = saturatingAdd(global.first_ns, fromSeconds(min_s));
  const Timestamp global_end = saturatingAdd(global.last_ns, fromSeconds(max_s));
  if (global_end < local.first_ns || global_begin > local.last_ns) {
    std::ostringstream msg;
    msg.precision(3);
    msg << std::fixed << "the streams do not overlap in time: " << local.role << " spans [" << toSeconds(local.first_ns) << ", "
        << toSeconds(local.last_ns) << "] s, " << global.role << " spans [" << toSeconds(global.first_ns) << ", "
        << toSeconds(global.last_ns) << "] s, and the time-offset search covers [" << min_s << ", " << max_s
        << "] s (use --time-offset-search or --wide-time-offset-search if the clocks differ)";
    throw io::InputError(local.source + " / " + global.source, 0, msg.str());
  }
}

MeasurementLog measurementLog(const LoadedInput& in) {
  MeasurementLog log;
  log.sensor = in.sensor;
  log.body = in.body;
  log.local = in.local.poses;
  if (in.imu) {
    for (const io::ImuReading& r : in.imu->readings) log.imu.push_back({r.t_ns, {r.gyro, r.accel}});
  }
  if (in.target_images) {
    for (const TargetImageCorners& image : in.target_images->images) {
      GlobalMeasurement m;
      m.t_c_ns = image.t_c_ns;
      m.corners = image.corners;
      log.global.push_back(std::move(m));
    }
  }
  const io::LoadedStream& g = in.global;
  for (std::size_t j = 0; j < g.positions.size(); ++j) {
    const auto& cov = g.position_covariances[j];
    GlobalMeasurement m;
    m.t_c_ns = g.positions[j].t_ns;
    m.r_ca_a = g.positions[j].r;
    if (cov) m.covariance = *cov;
    log.global.push_back(std::move(m));
  }
  for (std::size_t j = 0; j < g.poses.size(); ++j) {
    const auto& cov = g.pose_covariances[j];
    GlobalMeasurement m;
    m.t_c_ns = g.poses[j].t_ns;
    m.T_ac = g.poses[j].T_ab;
    if (cov) m.covariance = *cov;
    log.global.push_back(std::move(m));
  }
  return log;
}

}  // namespace obscal::tools
