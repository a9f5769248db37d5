// obscal_ros_node's target detection worker (tools/ros/src/target_detection_worker.h) without ROS:
// the bounded queue keeps the newest images and counts the dropped ones, every image is accounted
// for, detections come out in the order pushed, and an image of the wrong size stops the worker with
// an error naming the sizes. The images are blank (no target: counted as such) or a rendered
// AprilGrid (obscal::simulation's renderer, a known pose), and a decode that waits on a gate holds
// the worker busy while the queue fills.
#include <algorithm>
#include <condition_variable>
#include <mutex>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "obscal/simulation/camera_imu_scenario.h"
#include "target_detection_worker.h"

namespace obscal::ros_node {
namespace {

constexpr int kWidth = 64;
constexpr int kHeight = 48;

// Blocks decode() until opened.
class Gate {
 public:
  void open() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      open_ = true;
    }
    cv_.notify_all();
  }
  void wait() {
    std::unique_lock<std::mutex> lock(mutex_);
    cv_.wait(lock, [&] { return open_; });
  }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  bool open_ = false;
};

PendingImage blank(Timestamp t_ns, int width = kWidth, int height = kHeight) {
  return {t_ns, [width, height] { return cv::Mat(height, width, CV_8UC1, cv::Scalar(128)); }};
}

TEST(TargetDetectionWorkerTest, FullQueueDropsTheOldestWaitingImage) {
  TargetDetectionWorker worker(simulation::kalibrAprilGrid(), kWidth, kHeight, "/cam", "camchain.yaml (cam0)", 3);
  Gate gate;
  bool started = false;
  std::mutex started_mutex;
  std::condition_variable started_cv;
  worker.push({1, [&] {
                 {
                   std::lock_guard<std::mutex> lock(started_mutex);
                   started = true;
                 }
                 started_cv.notify_all();
                 gate.wait();
                 return cv::Mat(kHeight, kWidth, CV_8UC1, cv::Scalar(128));
               }});
  {
    std::unique_lock<std::mutex> lock(started_mutex);
    started_cv.wait(lock, [&] { return started; });  // image 1 is being detected, the queue is empty
  }
  for (Timestamp t = 2; t <= 7; ++t) worker.push(blank(t));  // 6 images for 3 places: 2, 3, 4 dropped
  EXPECT_EQ(worker.dropped(), 3u);
  gate.open();
  worker.waitIdle();
  EXPECT_EQ(worker.received(), 7u);
  EXPECT_EQ(worker.summary().images(), 4);  // 1 and the newest three, 5-7
  EXPECT_EQ(worker.summary().rejected(vision::RejectionReason::kNoTarget), 4);
  EXPECT_TRUE(worker.takeDetected().empty());
  EXPECT_FALSE(worker.error().has_value());
}

TEST(TargetDetectionWorkerTest, ImagesWithTheTargetComeOutInPushOrderWithTheirCorners) {
  simulation::CameraImuOptions options;
  options.camera = simulation::scaledCamera(simulation::eurocCam0(), 0.5);
  options.render.supersampling = 2;
  options.motion.duration_s = 3.0;
  const simulation::CameraImuRecording recording = simulation::simulateCameraImu(options);
  const int width = options.camera.width, height = options.camera.height;
  TargetDetectionWorker worker(options.target, width, height, "/cam", "camchain.yaml (cam0)", 8);
  for (std::size_t i : {0u, 10u, 20u}) {
    worker.push({recording.frameTimes()[i], [&recording, i] { return recording.frame(i).rendered.image; }});
  }
  worker.push(blank(recording.frameTimes()[30], width, height));
  worker.waitIdle();
  const std::vector<DetectedImage> detected = worker.takeDetected();
  ASSERT_EQ(detected.size(), 3u);
  EXPECT_EQ(worker.summary().images(), 4);
  EXPECT_EQ(worker.summary().accepted(), 3);
  for (std::size_t k = 0; k < detected.size(); ++k) {
    EXPECT_EQ(detected[k].t_ns, recording.frameTimes()[10 * k]);
    std::vector<int> ids;
    std::vector<Eigen::Vector2d> pixels;
    recording.cornersInView(10 * k, &ids, &pixels);
    ASSERT_GE(detected[k].corners.size(), 16u);
    for (const CornerObservation& c : detected[k].corners) {  // each corner near its true pixel
      const auto it = std::find(ids.begin(), ids.end(), c.id);
      ASSERT_NE(it, ids.end()) << "corner " << c.id << " is not in view";
      EXPECT_LT((pixels[static_cast<std::size_t>(it - ids.begin())] - c.pixel).norm(), 0.5) << "corner " << c.id;
    }
  }
  EXPECT_TRUE(worker.takeDetected().empty()) << "taken once";
}

TEST(TargetDetectionWorkerTest, AnImageOfAnotherSizeStopsTheWorkerNamingBothSizes) {
  TargetDetectionWorker worker(simulation::kalibrAprilGrid(), kWidth, kHeight, "/cam", "camchain.yaml (cam0)", 3);
  worker.push(blank(1));
  worker.push(blank(2, 2 * kWidth, 2 * kHeight));
  worker.waitIdle();
  ASSERT_TRUE(worker.error().has_value());
  EXPECT_NE(worker.error()->find("/cam image 2"), std::string::npos) << *worker.error();
  const std::string sizes = "128x96 pixels, but camchain.yaml (cam0) gives the resolution 64x48";
  EXPECT_NE(worker.error()->find(sizes), std::string::npos) << *worker.error();
  worker.push(blank(3));
  worker.waitIdle();
  EXPECT_EQ(worker.summary().images(), 1) << "nothing is detected after the error";
  EXPECT_EQ(worker.received(), 3u);
}

}  // namespace
}  // namespace obscal::ros_node
