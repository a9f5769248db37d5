// The AprilGrid half of TargetDetector (target_detector.h states the method): libapriltag with
// Kalibr's two-bit-border tag36h11, corner naming and sub-pixel refinement.
#pragma once

#include <opencv2/core.hpp>

#include "obscal/models/calibration_target.h"
#include "obscal/vision/target_detector.h"

struct apriltag_detector;
struct apriltag_family;

namespace obscal {
namespace vision {
namespace detail {

class AprilGridFinder {
 public:
  AprilGridFinder(const CalibrationTarget& target, const TargetDetectorOptions& options);
  ~AprilGridFinder();
  AprilGridFinder(const AprilGridFinder&) = delete;
  AprilGridFinder& operator=(const AprilGridFinder&) = delete;

  // The grid's corners in `image` (CV_8UC1), before the min_corners test.
  TargetDetection find(const cv::Mat& image);

 private:
  CalibrationTarget target_;
  TargetDetectorOptions options_;
  apriltag_family* library_family_;  // tag36h11 as libapriltag makes it: owns the codes
  apriltag_family* kalibr_family_;   // the same codes in a two-bit border
  std::vector<unsigned> bit_x_, bit_y_;
  apriltag_detector* detector_;
};

}  // namespace detail
}  // namespace vision
}  // namespace obscal
