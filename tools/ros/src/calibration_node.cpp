#include "calibration_node.h"

#include <diagnostic_msgs/DiagnosticArray.h>
#include <ros/callback_queue.h>
#include <geometry_msgs/TransformStamped.h>
#include <sensor_msgs/CompressedImage.h>
#include <sensor_msgs/Image.h>
#include <std_msgs/String.h>

#include "diagnostics.h"
#include "obscal/cli/imu_noise_file.h"
#include "obscal/core/errors.h"
#include "obscal/io/atomic_file.h"
#include "obscal/io/image_decoding.h"
#include "obscal/io/input_error.h"
#include "obscal/io/kalibr_target_config.h"
#include "obscal/io/ros_message_conversion.h"
#include "obscal/io/ros_message_sample.h"
#include "obscal/report/html_report.h"
#include "obscal/report/live_report.h"

namespace obscal::ros_node {
namespace {

// Generous queues: estimate() runs in the same single-threaded spinner and may take a few hundred
// milliseconds, during which a bag played fast must not overflow the queues (dropped messages
// would silently thin the data).
constexpr uint32_t kQueueSize = 100000;
// drain(): how long the connections must stay silent once the queue is empty, and the bound on
// the whole drain (both wall time: the played clock stops with the player).
const ros::WallDuration kDrainQuiet(1.0);
const ros::WallDuration kDrainLimit(30.0);

// A trusted extrinsic is re-broadcast only when it moved by a tenth of its tolerance, so that
// /tf_static does not churn with every estimate.
bool movedSignificantly(const SE3& a, const SE3& b, const CalibratorOptions& options) {
  const double rotation = (a.rotation() * b.rotation().inverse()).Log().norm();
  const double translation = (a.translation() - b.translation()).norm();
  return rotation > 0.1 * options.tolerances.rotation_rad || translation > 0.1 * options.tolerances.translation_m;
}

output::Document streamDocument(const StreamConverter& s) {
  output::Document out;
  out["topic"] = s.topic();
  out["type"] = s.type();
  out["messages"] = s.counts().messages;
  out["samples"] = s.counts().samples;
  out["rejected"] = {{"invalid", s.counts().invalid}};
  if (s.counts().no_fix > 0) out["rejected"]["no_fix"] = s.counts().no_fix;
  if (s.usesTf()) out["rejected"]["tf_unresolved"] = s.counts().tf_unresolved;
  return out;
}

// The sensor stream: ~global_topic, or with ~imu_topic and ~local_topic the odometry (configuration F),
// which takes the local stream's types and TFMessage frame pair.
StreamConverter sensorStream(ros::NodeHandle& nh, const tools::CalibrateConfig& c) {
  if (tools::sensorIsOdometry(c)) {
    return StreamConverter(StreamRole::kLocal, nh.resolveName(c.local_topic), c.local_parent_frame, c.local_child_frame,
                           c.use_record_time);
  }
  return StreamConverter(StreamRole::kGlobal, nh.resolveName(c.global_topic), c.global_parent_frame,
                         c.global_child_frame, c.use_record_time);
}

// The camchain entry `name` of `path`; InputError naming the file and the entries present otherwise.
io::KalibrCamera camchainEntry(const std::string& path, const std::string& name) {
  std::vector<io::KalibrCamera> cameras = io::readKalibrCamchain(path);
  std::string present;
  for (io::KalibrCamera& camera : cameras) {
    if (camera.name == name) return std::move(camera);
    present += (present.empty() ? "" : ", ") + camera.name;
  }
  throw io::InputError(path, 0, "no entry " + name + " (~camera); the file has " + present);
}

// How to decode one image message to grey, run later on the detection worker. Empty for another type;
// InputError for another definition of the type (messageAs).
std::function<cv::Mat()> imageDecoder(const topic_tools::ShapeShifter& message, const std::string& source,
                                      Timestamp& header_stamp_ns) {
  if (message.getDataType() == "sensor_msgs/Image") {
    const sensor_msgs::Image::ConstPtr image = io::messageAs<sensor_msgs::Image>(message);
    if (!image) throw io::InputError(source, 0, io::otherDefinition(message.getDataType()));
    header_stamp_ns = static_cast<Timestamp>(image->header.stamp.toNSec());
    return [image, source] {
      return io::grayFromRawImage({image->encoding, image->width, image->height, image->step,
                                   image->is_bigendian != 0, image->data.data(), image->data.size()},
                                  source);
    };
  }
  if (message.getDataType() == "sensor_msgs/CompressedImage") {
    const sensor_msgs::CompressedImage::ConstPtr image = io::messageAs<sensor_msgs::CompressedImage>(message);
    if (!image) throw io::InputError(source, 0, io::otherDefinition(message.getDataType()));
    header_stamp_ns = static_cast<Timestamp>(image->header.stamp.toNSec());
    return [image, source] { return io::grayFromEncodedImage(image->data.data(), image->data.size(), source); };
  }
  return {};
}

}  // namespace

CalibrationNode::CalibrationNode(ros::NodeHandle& nh, ros::NodeHandle& private_nh, NodeParameters parameters)
    : parameters_(std::move(parameters)),
      local_(StreamRole::kLocal, nh.resolveName(parameters_.calibrate.local_topic), parameters_.calibrate.local_parent_frame,
             parameters_.calibrate.local_child_frame, parameters_.calibrate.use_record_time),
      global_(sensorStream(nh, parameters_.calibrate)) {
  if (!parameters_.calibrate.imu_config.empty()) imu_noise_ = cli::readImuNoise(parameters_.calibrate.imu_config);
  if (parameters_.targetImages()) {
    camera_ = camchainEntry(parameters_.camchain, parameters_.camera);
    auto target_camera = std::make_shared<TargetCamera>(
        TargetCamera{camera_->camera, io::readKalibrTargetConfig(parameters_.target)});
    if (parameters_.pixel_noise_px) target_camera->pixel_sigma_px = *parameters_.pixel_noise_px;
    target_camera_ = std::move(target_camera);
  }
  // The calibrator's options are validated now (pose-sensor variant), so a bad value fails at start
  // and not at the first global message.
  Calibrator check(calibratorOptions(GlobalSensorKind::kPose));
  if (imuBody()) {
    imu_topic_ = nh.resolveName(parameters_.calibrate.imu_topic);
    imu_sub_ = nh.subscribe(imu_topic_, kQueueSize, &CalibrationNode::onImu, this);
  } else {
    local_sub_ = nh.subscribe(local_.topic(), kQueueSize, &CalibrationNode::onLocal, this);
  }
  if (parameters_.targetImages()) {
    image_topic_ = nh.resolveName(parameters_.image_topic);
    detection_ = std::make_unique<TargetDetectionWorker>(
        target_camera_->target, camera_->width, camera_->height, image_topic_,
        parameters_.camchain + " (" + parameters_.camera + ")", kMaxQueuedImages);
    calibrator_ = std::make_unique<Calibrator>(calibratorOptions(GlobalSensorKind::kPose));
    // Images are handed to the worker at once, so this queue only spans the node's thread being busy.
    image_sub_ = nh.subscribe(image_topic_, 100, &CalibrationNode::onImage, this);
  } else {
    global_sub_ = nh.subscribe(global_.topic(), kQueueSize, &CalibrationNode::onGlobal, this);
  }
  tf_static_sub_ = nh.subscribe("/tf_static", 100, &CalibrationNode::onTfStatic, this);
  result_pub_ = private_nh.advertise<std_msgs::String>("result", 1, /*latch=*/true);
  diagnostics_pub_ = nh.advertise<diagnostic_msgs::DiagnosticArray>("/diagnostics", 10);
  timer_ = nh.createWallTimer(ros::WallDuration(parameters_.estimate_period_s), &CalibrationNode::onTimer, this);
}

CalibratorOptions CalibrationNode::calibratorOptions(GlobalSensorKind sensor) const {
  CalibratorOptions o = tools::toCalibratorOptions(parameters_.calibrate.calibration, sensor);
  if (imuBody()) {
    o.body_kind = BodySensorKind::kImu;
    if (!parameters_.calibrate.imu_config.empty()) o.imu_noise = imu_noise_;
  }
  if (tools::sensorIsOdometry(parameters_.calibrate)) o.pose_residuals = PoseResiduals::kIncrements;
  if (parameters_.targetImages()) {
    o.pose_residuals = PoseResiduals::kTargetCorners;
    o.target_camera = target_camera_;
    if (parameters_.pixel_noise_px) o.estimate_noise_from_data = false;  // a given noise level is used as given
  }
  return o;
}

void CalibrationNode::failConfiguration(const std::string& why) {
  ROS_FATAL("obscal_ros_node: %s", why.c_str());
  configuration_failed_ = true;
  ros::requestShutdown();
}

void CalibrationNode::onLocal(const topic_tools::ShapeShifter::ConstPtr& message) {
  ++inputs_handled_;
  if (configuration_failed_) return;
  try {
    for (const Sample& s : local_.convert(*message, ros::Time::now())) feedLocal(s);
  } catch (const InvalidArgument& e) {
    failConfiguration(e.what());
  }
}

void CalibrationNode::onImu(const sensor_msgs::Imu::ConstPtr& message) {
  ++inputs_handled_;
  ++imu_messages_;
  if (configuration_failed_) return;
  const ros::Time stamp = parameters_.calibrate.use_record_time ? ros::Time::now() : message->header.stamp;
  const io::ImuReading r = io::imuReadingOf(*message, static_cast<Timestamp>(stamp.toNSec()));
  feedImu({r.t_ns, ImuSample{r.gyro, r.accel}});
}

void CalibrationNode::onGlobal(const topic_tools::ShapeShifter::ConstPtr& message) {
  ++inputs_handled_;
  if (configuration_failed_) return;
  try {
    const std::vector<Sample> samples = global_.convert(*message, ros::Time::now());
    if (!calibrator_) {
      calibrator_ = std::make_unique<Calibrator>(
          calibratorOptions(global_.isPositionStream() ? GlobalSensorKind::kPosition : GlobalSensorKind::kPose));
      ROS_INFO("obscal_ros_node: sensor stream %s is %s (%s); calibrating", global_.topic().c_str(),
               tools::sensorIsOdometry(parameters_.calibrate) ? "odometry poses, used by their increments"
               : global_.isPositionStream()                   ? "positions"
                                                              : "poses",
               global_.type().c_str());
      for (const Sample& s : held_local_) calibrator_->addLocalPose(s.t_ns, s.T);
      for (const StampedImuSample& s : held_imu_) calibrator_->addImu(s.t_ns, s.sample);
      held_local_.clear();
      held_local_.shrink_to_fit();
      held_imu_.clear();
      held_imu_.shrink_to_fit();
    }
    for (const Sample& s : samples) feedGlobal(s);
  } catch (const InvalidArgument& e) {
    failConfiguration(e.what());
  }
}

void CalibrationNode::onImage(const topic_tools::ShapeShifter::ConstPtr& message) {
  ++inputs_handled_;
  if (configuration_failed_) return;
  const std::string& type = message->getDataType();
  if (!image_type_.empty() && type != image_type_) {
    failConfiguration("topic " + image_topic_ + " changed its type from " + image_type_ + " to " + type);
    return;
  }
  Timestamp header_ns = 0;
  std::function<cv::Mat()> decode;
  try {
    decode = imageDecoder(*message, image_topic_ + " message " + std::to_string(detection_->received() + 1), header_ns);
  } catch (const io::InputError& e) {  // another definition of the image type: so will the next messages be
    failConfiguration(e.what());
    return;
  }
  if (!decode) {
    failConfiguration("topic " + image_topic_ + " (~image_topic) has type " + type +
                      "; supported: sensor_msgs/Image, sensor_msgs/CompressedImage");
    return;
  }
  image_type_ = type;
  const Timestamp t_ns =
      parameters_.calibrate.use_record_time ? static_cast<Timestamp>(ros::Time::now().toNSec()) : header_ns;
  detection_->push({t_ns, std::move(decode)});
  feedDetections();
}

void CalibrationNode::feedDetections() {
  if (!detection_ || configuration_failed_) return;
  for (const DetectedImage& image : detection_->takeDetected()) {
    calibrator_->addTargetCorners(image.t_ns, image.corners);  // refusals counted (rejected_bad_target_view)
    new_data_ = true;
  }
  if (const std::optional<std::string> error = detection_->error()) failConfiguration(*error);
}

void CalibrationNode::onTfStatic(const tf2_msgs::TFMessage::ConstPtr& message) {
  local_.addStatic(*message);
  global_.addStatic(*message);
}

void CalibrationNode::feedLocal(const Sample& s) {
  if (!calibrator_) {
    if (held_local_.size() == kMaxHeldLocal) {
      held_local_.erase(held_local_.begin());
      ++dropped_held_local_;
    }
    held_local_.push_back(s);
    return;
  }
  calibrator_->addLocalPose(s.t_ns, s.T);  // rejections are counted by the calibrator (document "counts")
  new_data_ = true;
}

void CalibrationNode::feedImu(const StampedImuSample& s) {
  if (!calibrator_) {
    if (held_imu_.size() == kMaxHeldLocal) {
      held_imu_.erase(held_imu_.begin());
      ++dropped_held_local_;
    }
    held_imu_.push_back(s);
    return;
  }
  calibrator_->addImu(s.t_ns, s.sample);  // rejections (non-finite, out of order) are counted by the calibrator
  new_data_ = true;
}

void CalibrationNode::feedGlobal(const Sample& s) {
  if (s.kind == GlobalSensorKind::kPosition) {
    calibrator_->addGlobalPosition(s.t_ns, s.r, s.position_covariance ? &*s.position_covariance : nullptr);
  } else {
    calibrator_->addGlobalPose(s.t_ns, s.T, s.pose_covariance ? &*s.pose_covariance : nullptr);
  }
  new_data_ = true;
}

void CalibrationNode::onTimer(const ros::WallTimerEvent&) {
  feedDetections();
  if (!calibrator_ || !new_data_ || configuration_failed_) return;
  new_data_ = false;
  // estimate() initialises the calibrator with whatever data it holds; asked too early it would
  // initialise from a few seconds of data instead of options.initialisation_duration_s. Until the
  // calibrator has initialised itself, only the waiting state is reported.
  if (!calibrator_->initialised()) {
    CalibrationEstimate waiting;
    waiting.sensor = calibrator_->options().global_kind;
    waiting.status = "waiting for data: the calibrator initialises after initialisation_duration_s (" +
                     std::to_string(calibrator_->options().initialisation_duration_s) + " s) of overlapping data";
    waiting.counts = calibrator_->counts();
    publish(waiting);
    return;
  }
  publish(calibrator_->estimate(ConsistencyRefresh::kIfStale));
}

output::Document CalibrationNode::document(const CalibrationEstimate& estimate) const {
  const CalibratorOptions options = calibrator_ ? calibrator_->options() : calibratorOptions(estimate.sensor);
  output::Document doc = output::calibrationDocument(estimate, options);
  output::Document input;
  const char* body = imuBody() ? "imu" : "local";
  if (imuBody()) {
    input[body] = {{"topic", imu_topic_}, {"type", "sensor_msgs/Imu"}, {"messages", imu_messages_}};
  } else {
    input[body] = streamDocument(local_);
  }
  if (parameters_.targetImages()) {
    input["camera"] = cameraDocument();
  } else {
    input["global"] = streamDocument(global_);
  }
  if (dropped_held_local_ > 0) input[body]["rejected"]["held_before_global_overflow"] = dropped_held_local_;
  if (const auto& o = global_.enuOrigin()) {
    input["global"]["enu_origin_lat_lon_alt"] = {o->latitude_deg, o->longitude_deg, o->altitude_m};
  }
  input["stamps"] = parameters_.calibrate.use_record_time ? "receipt time" : "header stamps";
  doc["input"] = input;
  return doc;
}

output::Document CalibrationNode::cameraDocument() const {
  const vision::DetectionSummary d = detection_->summary();
  using vision::RejectionReason;
  output::Document out;
  out["topic"] = image_topic_;
  out["type"] = image_type_;
  out["messages"] = detection_->received();
  out["camchain"] = parameters_.camchain;
  out["camera"] = parameters_.camera;
  out["target"] = parameters_.target;
  out["detected"] = d.images();
  out["with_target"] = d.accepted();
  out["rejected"] = {{"no_target", d.rejected(RejectionReason::kNoTarget)},
                     {"only_foreign_tags", d.rejected(RejectionReason::kForeignTagsOnly)},
                     {"too_few_corners", d.rejected(RejectionReason::kTooFewCorners)},
                     {"ambiguous_orientation", d.rejected(RejectionReason::kAmbiguousOrientation)},
                     {"dropped_detection_queue_full", detection_->dropped()}};
  return out;
}

ImageCounts CalibrationNode::imageCounts() const {
  const vision::DetectionSummary d = detection_->summary();
  return {detection_->received(), static_cast<std::size_t>(d.accepted()),
          static_cast<std::size_t>(d.images() - d.accepted()), detection_->dropped()};
}

void CalibrationNode::publish(const CalibrationEstimate& estimate) {
  if (parameters_.publish_tf && staticTransformWithheldReason(estimate).empty() &&
      (!published_T_bc_ || movedSignificantly(*published_T_bc_, estimate.T_bc, calibrator_->options()))) {
    geometry_msgs::TransformStamped t;
    t.header.stamp = ros::Time::now();
    t.header.frame_id = parameters_.calibrate.body_frame;
    t.child_frame_id = parameters_.calibrate.sensor_frame;
    t.transform = io::transformToRos(estimate.T_bc);
    static_broadcaster_.sendTransform(t);
    published_T_bc_ = estimate.T_bc;
    ROS_INFO("obscal_ros_node: trusted extrinsic published on /tf_static (%s -> %s)", t.header.frame_id.c_str(),
             t.child_frame_id.c_str());
  }

  std_msgs::String result;
  result.data = output::renderJson(document(estimate));
  result_pub_.publish(result);

  diagnostic_msgs::DiagnosticArray diagnostics;
  diagnostics.header.stamp = ros::Time::now();
  diagnostics.status = diagnosticsOf(estimate, ros::this_node::getName(), parameters_.calibrate.sensor_frame,
                                     published_T_bc_.has_value());
  if (detection_) addImageCounts(diagnostics.status.front(), imageCounts());
  diagnostics_pub_.publish(diagnostics);
}

std::size_t CalibrationNode::drain() {
  timer_.stop();
  ros::CallbackQueue& queue = *ros::getGlobalCallbackQueue();
  const std::size_t before = inputs_handled_;
  const ros::WallTime deadline = ros::WallTime::now() + kDrainLimit;
  std::size_t seen = inputs_handled_;
  ros::WallTime last_input = ros::WallTime::now();
  while (ros::ok() && ros::WallTime::now() < deadline) {
    queue.callAvailable(ros::WallDuration(0.02));
    const ros::WallTime now = ros::WallTime::now();
    if (inputs_handled_ != seen) {
      seen = inputs_handled_;
      last_input = now;
    }
    if (!queue.isEmpty()) continue;
    ros::Subscriber& body = imuBody() ? imu_sub_ : local_sub_;
    ros::Subscriber& sensor = parameters_.targetImages() ? image_sub_ : global_sub_;
    const bool senders_gone = body.getNumPublishers() == 0 && sensor.getNumPublishers() == 0;
    if (senders_gone || now - last_input > kDrainQuiet) break;
  }
  if (ros::WallTime::now() >= deadline) {
    ROS_WARN("obscal_ros_node: inputs still arriving after %.0f s of shutdown; finishing with what was received",
             kDrainLimit.toSec());
  }
  if (detection_) {  // every image received is detected and fed, as every message is
    detection_->waitIdle();
    feedDetections();
  }
  return inputs_handled_ - before;
}

CalibrationEstimate CalibrationNode::finish() {
  timer_.stop();
  CalibrationEstimate estimate;
  if (calibrator_) {
    estimate = calibrator_->estimate(ConsistencyRefresh::kFresh);  // the final verdict, as the offline tool's
  } else {
    estimate.sensor = global_.isPositionStream() ? GlobalSensorKind::kPosition : GlobalSensorKind::kPose;
    estimate.status = "waiting for data: no sensor message received on " + global_.topic();
  }
  const output::Document doc = document(estimate);
  const std::string path = resultPath(parameters_);
  io::writeTextFileAtomically(path, parameters_.calibrate.json ? output::renderJson(doc) : output::renderYaml(doc));
  ROS_INFO("obscal_ros_node: result written to %s", path.c_str());
  if (detection_) {
    const ImageCounts images = imageCounts();
    ROS_INFO("obscal_ros_node: %zu images on %s: %zu with the target, %zu without, %zu dropped (detection behind)",
             images.received, image_topic_.c_str(), images.with_target, images.without_target, images.dropped);
    writeCamchain(estimate);
  }
  if (!parameters_.report_path.empty()) {
    const std::string sensor_topic = parameters_.targetImages() ? image_topic_ : global_.topic();
    const std::string title = "obscal_ros_node: " + (imuBody() ? imu_topic_ : local_.topic()) + " vs " + sensor_topic;
    report::writeHtmlReport(parameters_.report_path, report::liveReport("obscal_ros_node", title, estimate, doc.at("input")));
    ROS_INFO("obscal_ros_node: report written to %s", parameters_.report_path.c_str());
  }
  return estimate;
}

void CalibrationNode::writeCamchain(const CalibrationEstimate& estimate) const {
  if (parameters_.camchain_out.empty()) return;
  if (!estimate.valid) {
    ROS_WARN("obscal_ros_node: ~camchain_out %s not written: no estimate (%s)", parameters_.camchain_out.c_str(),
             estimate.status.c_str());
    return;
  }
  const io::KalibrCamera camera = io::calibratedImucamCamera(*camera_, estimate.T_bc, estimate.tau_bc_s, image_topic_);
  io::writeKalibrCamchainImucam(parameters_.camchain_out, {camera});
  ROS_INFO("obscal_ros_node: camchain-imucam written to %s", parameters_.camchain_out.c_str());
}

}  // namespace obscal::ros_node
