// Target detection off the subscriber thread, for obscal_ros_node's ~image_topic: detecting a
// target costs ~100-140 ms per 752x480 image on two cores, more than a 20 Hz camera's period, so
// the node cannot detect every image inside its callbacks (which also feed the IMU and run the
// estimates). The callback hands each image to push(); one worker thread decodes and detects them in
// arrival order; the node's thread takes the finished detections with takeDetected() and feeds them
// to the calibrator (which stays single-threaded: only the node's thread calls it).
//
// Contract
//   Bounded queue, newest kept: push() on a full queue (capacity images waiting, besides the one
//   being detected) drops the oldest waiting image and counts it (dropped()). Images are detected in
//   the order pushed, so takeDetected() returns them in that order (the node pushes them in arrival
//   order; the calibrator refuses and counts a stamp not after the previous one). Only images with
//   an accepted detection are returned; every detected image is counted in summary() (with the
//   target, or rejected by reason).
//   An image that cannot be decoded, or whose size is not width x height (the camchain's
//   resolution: intrinsics for another image size), stops the detection: error() then says why,
//   naming the topic, the image's index from 1 and the camchain, and later images are discarded
//   uncounted (the node fails its configuration on it).
//   waitIdle() blocks until no image waits and none is being detected. The destructor stops the
//   thread after the image being detected (waiting ones are discarded).
#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "obscal/core/time.h"
#include "obscal/models/calibration_target.h"
#include "obscal/models/corner_observation.h"
#include "obscal/vision/detection_summary.h"
#include "obscal/vision/target_detector.h"

namespace obscal::ros_node {

// An image as received: its stamp and how to decode it to 8-bit grey (io/image_decoding.h; throws
// io::InputError), run on the worker thread.
struct PendingImage {
  Timestamp t_ns = 0;
  std::function<cv::Mat()> decode;
};

// An image with the target: its corners (ids ascending), stamped in the camera's clock.
struct DetectedImage {
  Timestamp t_ns = 0;
  std::vector<CornerObservation> corners;
};

class TargetDetectionWorker {
 public:
  // `expected` names the camchain entry the size comes from, for the error message.
  TargetDetectionWorker(const CalibrationTarget& target, int width, int height, std::string topic,
                        std::string expected, std::size_t capacity);
  ~TargetDetectionWorker();
  TargetDetectionWorker(const TargetDetectionWorker&) = delete;
  TargetDetectionWorker& operator=(const TargetDetectionWorker&) = delete;

  void push(PendingImage image);
  std::vector<DetectedImage> takeDetected();
  void waitIdle();

  std::size_t received() const;
  std::size_t dropped() const;
  vision::DetectionSummary summary() const;
  std::optional<std::string> error() const;

 private:
  void run();
  // Decodes and detects one image (no lock held); throws io::InputError for a bad image.
  std::optional<DetectedImage> detect(const PendingImage& image, std::size_t index, vision::TargetDetection& detection);

  vision::TargetDetector detector_;  // used by the worker thread only
  const int width_, height_;
  const std::string topic_, expected_;
  const std::size_t capacity_;

  mutable std::mutex mutex_;
  std::condition_variable wake_, idle_;
  std::deque<PendingImage> waiting_;
  std::vector<DetectedImage> detected_;
  vision::DetectionSummary summary_;
  std::size_t received_ = 0, dropped_ = 0;
  bool busy_ = false, stop_ = false;
  std::optional<std::string> error_;
  std::thread thread_;  // last: started once every member above exists
};

}  // namespace obscal::ros_node
