// Against OpenCV's hand-eye methods (cv::calibrateHandEye: TSAI, PARK, HORAUD, ANDREFF, DANIILIDIS)
// on the same simulated data, with time offsets of 0, 20 and 50 ms. Hand-eye pairs each global pose
// with the odometry pose at the global stamp, ignoring the offset, as a user of those tools would.
#pragma once

namespace obscal::bench {

void runHandEyeBench(int runs, int pairs);

}  // namespace obscal::bench
