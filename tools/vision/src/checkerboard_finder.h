// The checkerboard half of TargetDetector (target_detector.h states the method): OpenCV's
// findChessboardCornersSB, then the corners named by the board's handedness and square colours.
#pragma once

#include <opencv2/core.hpp>

#include "obscal/models/calibration_target.h"
#include "obscal/vision/target_detector.h"

namespace obscal {
namespace vision {
namespace detail {

// Throws InvalidArgument naming targetCols and targetRows when their sum is even.
void requireOrientableCheckerboard(const CalibrationTarget& target);

// The board's corners in `image` (CV_8UC1), before the min_corners test.
TargetDetection findCheckerboard(const CalibrationTarget& target, const cv::Mat& image);

}  // namespace detail
}  // namespace vision
}  // namespace obscal
