#include "calibration_node.h"

#include <diagnostic_msgs/DiagnosticArray.h>
#include <ros/callback_queue.h>
#include <geometry_msgs/TransformStamped.h>
#include <std_msgs/String.h>

#include "diagnostics.h"
#include "obscal/cli/imu_noise_file.h"
#include "obscal/core/errors.h"
#include "obscal/io/atomic_file.h"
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

}  // namespace

CalibrationNode::CalibrationNode(ros::NodeHandle& nh, ros::NodeHandle& private_nh, NodeParameters parameters)
    : parameters_(std::move(parameters)),
      local_(StreamRole::kLocal, nh.resolveName(parameters_.calibrate.local_topic), parameters_.calibrate.local_parent_frame,
             parameters_.calibrate.local_child_frame, parameters_.calibrate.use_record_time),
      global_(sensorStream(nh, parameters_.calibrate)) {
  if (!parameters_.calibrate.imu_config.empty()) imu_noise_ = cli::readImuNoise(parameters_.calibrate.imu_config);
  // The calibrator's options are validated now (pose-sensor variant), so a bad value fails at start
  // and not at the first global message.
  Calibrator check(calibratorOptions(GlobalSensorKind::kPose));
  if (imuBody()) {
    imu_topic_ = nh.resolveName(parameters_.calibrate.imu_topic);
    imu_sub_ = nh.subscribe(imu_topic_, kQueueSize, &CalibrationNode::onImu, this);
  } else {
    local_sub_ = nh.subscribe(local_.topic(), kQueueSize, &CalibrationNode::onLocal, this);
  }
  global_sub_ = nh.subscribe(global_.topic(), kQueueSize, &CalibrationNode::onGlobal, this);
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
  if (!calibrator_ || !new_data_) return;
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
  input["global"] = streamDocument(global_);
  if (dropped_held_local_ > 0) input[body]["rejected"]["held_before_global_overflow"] = dropped_held_local_;
  if (const auto& o = global_.enuOrigin()) {
    input["global"]["enu_origin_lat_lon_alt"] = {o->latitude_deg, o->longitude_deg, o->altitude_m};
  }
  input["stamps"] = parameters_.calibrate.use_record_time ? "receipt time" : "header stamps";
  doc["input"] = input;
  return doc;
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
    const bool senders_gone = body.getNumPublishers() == 0 && global_sub_.getNumPublishers() == 0;
    if (senders_gone || now - last_input > kDrainQuiet) break;
  }
  if (ros::WallTime::now() >= deadline) {
    ROS_WARN("obscal_ros_node: inputs still arriving after %.0f s of shutdown; finishing with what was received",
             kDrainLimit.toSec());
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
  if (!parameters_.report_path.empty()) {
    report::writeHtmlReport(parameters_.report_path,
                            report::liveReport("obscal_ros_node", "obscal_ros_node: " + (imuBody() ? imu_topic_ : local_.topic()) + " vs " + global_.topic(),
                                               estimate, doc.at("input")));
    ROS_INFO("obscal_ros_node: report written to %s", parameters_.report_path.c_str());
  }
  return estimate;
}

}  // namespace obscal::ros_node
