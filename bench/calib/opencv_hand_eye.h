// OpenCV's hand-eye methods (cv::calibrateHandEye: TSAI, PARK, HORAUD, ANDREFF, DANIILIDIS) on
// simulated data, as a user of those tools would call them: each chosen global pose paired with the
// odometry pose at one body time, the global stamp plus a time offset the user supplies (0 when they
// ignore it). The result cam -> gripper is T_bc.
#pragma once

#include <array>
#include <vector>

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include "calibration_data.h"

namespace obscal::bench {

struct HandEyeMethod {
  const char* name;
  cv::HandEyeCalibrationMethod id;
};
extern const std::array<HandEyeMethod, 5> kHandEyeMethods;

// Rotation error [rad] and translation error [m] of an extrinsic against the truth.
struct ExtrinsicError {
  double rotation = 0.0;
  double translation = 0.0;
};
ExtrinsicError extrinsicError(const SE3& estimate, const SE3& truth);

// The hand-eye inputs: T_ob (gripper -> base) at each chosen global stamp, and T_ac^-1 (world ->
// sensor, i.e. target -> cam).
struct HandEyePairs {
  std::vector<cv::Mat> R_gripper2base, t_gripper2base, R_target2cam, t_target2cam;
};

// Up to `pairs` global samples spread evenly over those with odometry at t_c + pairing_tau_s.
HandEyePairs makePairs(const test::CalibrationCase& c, const simulation::SimulatedData& data, int pairs,
                       double pairing_tau_s = 0.0);

SE3 handEye(const HandEyePairs& p, cv::HandEyeCalibrationMethod method);

}  // namespace obscal::bench
