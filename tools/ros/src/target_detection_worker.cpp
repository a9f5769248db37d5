#include "target_detection_worker.h"

#include <utility>

#include "obscal/io/input_error.h"

namespace obscal::ros_node {

TargetDetectionWorker::TargetDetectionWorker(const CalibrationTarget& target, int width, int height, std::string topic,
                                             std::string expected, std::size_t capacity)
    : detector_(target),
      width_(width),
      height_(height),
      topic_(std::move(topic)),
      expected_(std::move(expected)),
      capacity_(capacity),
      thread_(&TargetDetectionWorker::run, this) {}

TargetDetectionWorker::~TargetDetectionWorker() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void TargetDetectionWorker::push(PendingImage image) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++received_;
    if (error_) return;
    if (waiting_.size() == capacity_) {
      waiting_.pop_front();
      ++dropped_;
    }
    waiting_.push_back(std::move(image));
  }
  wake_.notify_one();
}

std::vector<DetectedImage> TargetDetectionWorker::takeDetected() {
  std::lock_guard<std::mutex> lock(mutex_);
  return std::exchange(detected_, {});
}

void TargetDetectionWorker::waitIdle() {
  std::unique_lock<std::mutex> lock(mutex_);
  idle_.wait(lock, [&] { return waiting_.empty() && !busy_; });
}

std::size_t TargetDetectionWorker::received() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return received_;
}

std::size_t TargetDetectionWorker::dropped() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return dropped_;
}

vision::DetectionSummary TargetDetectionWorker::summary() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return summary_;
}

std::optional<std::string> TargetDetectionWorker::error() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return error_;
}

void TargetDetectionWorker::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  std::size_t index = 0;  // images taken from the queue, for messages
  while (true) {
    wake_.wait(lock, [&] { return stop_ || !waiting_.empty(); });
    if (stop_) return;
    const PendingImage image = std::move(waiting_.front());
    waiting_.pop_front();
    busy_ = true;
    ++index;
    lock.unlock();
    vision::TargetDetection detection;
    std::optional<DetectedImage> found;
    std::optional<std::string> failure;
    try {
      found = detect(image, index, detection);
    } catch (const InvalidArgument& e) {  // io::InputError from decoding, or the size above
      failure = e.what();
    }
    lock.lock();
    busy_ = false;
    if (failure) {
      error_ = failure;
      waiting_.clear();
    } else {
      summary_.add(detection);
      if (found) detected_.push_back(std::move(*found));
    }
    if (waiting_.empty()) idle_.notify_all();
  }
}

std::optional<DetectedImage> TargetDetectionWorker::detect(const PendingImage& image, std::size_t index,
                                                           vision::TargetDetection& detection) {
  const cv::Mat gray = image.decode();
  if (gray.cols != width_ || gray.rows != height_) {
    throw io::InputError(topic_ + " image " + std::to_string(index), 0,
                         "the image is " + std::to_string(gray.cols) + "x" + std::to_string(gray.rows) + " pixels, but " +
                             expected_ + " gives the resolution " + std::to_string(width_) + "x" +
                             std::to_string(height_) + ": intrinsics for another image size (~camchain, ~camera)");
  }
  detection = detector_.detect(gray);
  if (!detection.accepted()) return std::nullopt;
  DetectedImage out{image.t_ns, {}};
  out.corners.reserve(detection.corner_ids.size());
  for (std::size_t k = 0; k < detection.corner_ids.size(); ++k) {
    out.corners.push_back({detection.corner_ids[k], detection.corner_pixels[k]});
  }
  return out;
}

}  // namespace obscal::ros_node
