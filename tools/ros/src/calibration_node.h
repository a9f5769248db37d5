// obscal_ros_node's adapter: ROS topics in, Calibrator calls, results out. No estimation logic
// lives here; every number comes from obscal::Calibrator (calib/calibrator).
//
// In: ~local_topic and ~global_topic, subscribed as topic_tools::ShapeShifter (the type is read
// from each connection, see stream_converter.h), and /tf_static when either is a TFMessage topic.
// With ~imu_topic instead of ~local_topic the body is an IMU (sensor_msgs/Imu, converted as the bag
// reader does: io::imuReadingOf; noise from ~imu_config, else the engine's default). With ~imu_topic
// and ~local_topic (no ~global_topic) the odometry on ~local_topic is the sensor, of which only the
// increments enter (PoseResiduals::kIncrements, configuration F, as obscal_calibrate --imu-topic
// --local-topic): it takes the local stream's types and frame pair, and fills the sensor's place
// (global_, the "global" input section) in everything below.
// The calibrator needs to know whether the global sensor gives poses or positions, so it is built
// when the first global message shows its type; body samples received before that are held (up to
// kMaxHeldLocal, oldest dropped) and fed first.
// With ~image_topic (and ~imu_topic as the body) the sensor is a camera seeing a calibration target
// (PoseResiduals::kTargetCorners; ~target, ~camchain's entry ~camera): images (sensor_msgs/Image or
// CompressedImage, told by each connection's type) are detected off the callbacks by a
// TargetDetectionWorker (bounded queue, newest kept, drops counted), and their corners reach the
// calibrator on the node's thread, in arrival order, later than the IMU samples of their time (the
// calibrator takes the two streams interleaved in any order, each in time order). The calibrator is
// built at start (the sensor's kind is known). finish() also writes ~camchain_out.
// Out, every ~estimate_period_s of wall time while new data arrive (before the calibrator has
// initialised itself only its waiting state, see onTimer): ~result (std_msgs/String, latched:
// the JSON result document, same schema as obscal_calibrate's file), /diagnostics
// (diagnostic_msgs/DiagnosticArray, diagnostics.h) and, only once every extrinsic block is trusted,
// the extrinsic on /tf_static (~body_frame -> ~sensor_frame; for a position sensor the rotation is
// identity: only the lever arm is estimated). finish() makes the final estimate and writes the result
// file (and, with ~report_path, the HTML report) atomically.
// Shutdown: drain() first processes every message already received (what waits in the callback
// queue, and what the transport still delivers from the open connections), so that a SIGINT right
// after the last message was published loses nothing; then finish().
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <ros/ros.h>
#include <sensor_msgs/Imu.h>
#include <tf2_msgs/TFMessage.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <topic_tools/shape_shifter.h>

#include "diagnostics.h"
#include "node_parameters.h"
#include "obscal/calib/calibrator.h"
#include "obscal/io/kalibr_camchain.h"
#include "obscal/output/result_document.h"
#include "stream_converter.h"
#include "target_detection_worker.h"

namespace obscal::ros_node {

class CalibrationNode {
 public:
  static constexpr std::size_t kMaxHeldLocal = 200000;
  // Images waiting for detection (~image_topic): half a second of a 20 Hz camera, so that an
  // estimate blocking the node's thread for a few hundred milliseconds drops none.
  static constexpr std::size_t kMaxQueuedImages = 10;

  CalibrationNode(ros::NodeHandle& nh, ros::NodeHandle& private_nh, NodeParameters parameters);

  // Stops the periodic estimates and handles every queued input callback on the calling thread,
  // until the queue is empty and either no input publisher is connected any more (a player that
  // exited: its connection was read to the end) or no input arrived for kDrainQuiet; at most
  // kDrainLimit (a publisher that never pauses). Returns the number of input messages handled.
  std::size_t drain();
  // Final estimate (no publishing: the node may be shutting down) and the result file (and
  // ~camchain_out when the estimate is valid). Returns the estimate; throws obscal::Error if a file
  // cannot be written.
  CalibrationEstimate finish();
  // True when a topic delivered an unsupported type (the node then requested shutdown).
  bool configurationFailed() const { return configuration_failed_; }

 private:
  void onLocal(const topic_tools::ShapeShifter::ConstPtr& message);
  void onImu(const sensor_msgs::Imu::ConstPtr& message);
  void onImage(const topic_tools::ShapeShifter::ConstPtr& message);
  // Feeds the finished detections to the calibrator; fails the configuration on the worker's error.
  void feedDetections();
  void writeCamchain(const CalibrationEstimate& estimate) const;
  output::Document cameraDocument() const;  // the result's input.camera
  ImageCounts imageCounts() const;
  void onGlobal(const topic_tools::ShapeShifter::ConstPtr& message);
  void onTfStatic(const tf2_msgs::TFMessage::ConstPtr& message);
  void onTimer(const ros::WallTimerEvent& event);
  void feedLocal(const Sample& sample);
  void feedImu(const StampedImuSample& sample);
  bool imuBody() const { return !parameters_.calibrate.imu_topic.empty(); }
  CalibratorOptions calibratorOptions(GlobalSensorKind sensor) const;
  void feedGlobal(const Sample& sample);
  void failConfiguration(const std::string& why);
  output::Document document(const CalibrationEstimate& estimate) const;
  void publish(const CalibrationEstimate& estimate);

  NodeParameters parameters_;
  StreamConverter local_, global_;  // body odometry; the sensor (~global_topic, or the odometry in configuration F)
  std::unique_ptr<Calibrator> calibrator_;  // built at the first global message
  std::vector<Sample> held_local_;
  std::vector<StampedImuSample> held_imu_;
  ImuNoiseDensities imu_noise_;     // from ~imu_config (read once, at start)
  // ~image_topic: the camchain entry (intrinsics passed through to ~camchain_out), the camera and
  // target for the calibrator, the detection worker, the image topic's type once known.
  std::optional<io::KalibrCamera> camera_;
  std::shared_ptr<const TargetCamera> target_camera_;
  std::unique_ptr<TargetDetectionWorker> detection_;
  std::string image_topic_, image_type_;
  std::string imu_topic_;           // resolved
  std::size_t imu_messages_ = 0;
  std::size_t dropped_held_local_ = 0;
  bool new_data_ = false;
  std::size_t inputs_handled_ = 0;  // local and global messages, for drain()
  bool configuration_failed_ = false;

  ros::Subscriber local_sub_, imu_sub_, global_sub_, image_sub_, tf_static_sub_;
  ros::Publisher result_pub_, diagnostics_pub_;
  tf2_ros::StaticTransformBroadcaster static_broadcaster_;
  std::optional<SE3> published_T_bc_;
  ros::WallTimer timer_;
};

}  // namespace obscal::ros_node
