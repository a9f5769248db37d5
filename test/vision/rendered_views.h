// Test views of rendered targets: a small camera (half of EuRoC's cam0, with its radtan distortion),
// camera poses about a target, and the error of a detection against the rendered truth.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <Eigen/Core>

#include "obscal/models/pinhole_camera.h"
#include "obscal/simulation/target_renderer.h"
#include "obscal/vision/target_detector.h"

namespace obscal::test {

constexpr int kWidth = 376;
constexpr int kHeight = 240;

// scale 2: EuRoC's full 752 x 480 camera.
inline PinholeCamera pinholeCamera(double scale = 1.0) {
  return PinholeCamera(DistortionModel::kNone, {229.3 * scale, 228.6 * scale, 183.6 * scale, 124.2 * scale}, {});
}
inline PinholeCamera radtanCamera(double scale = 1.0) {
  return PinholeCamera(DistortionModel::kRadTan, {229.3 * scale, 228.6 * scale, 183.6 * scale, 124.2 * scale},
                       {-0.28340811, 0.07395907, 0.00019359, 1.76187114e-05});
}

// A camera `distance` from the target point `centre_t`, its line of sight `tilt_deg` from the target's
// normal (tilted about the target's y axis, towards +x), turned `roll_deg` about its own axis.
inline SE3 viewOf(const Eigen::Vector3d& centre_t, double distance, double tilt_deg = 0.0, double roll_deg = 0.0) {
  const double tilt = tilt_deg * M_PI / 180.0;
  const Eigen::Vector3d position = centre_t + distance * Eigen::Vector3d(std::sin(tilt), 0.0, std::cos(tilt));
  return SE3(SO3::Exp(Eigen::Vector3d(0.0, 0.0, roll_deg * M_PI / 180.0)), Eigen::Vector3d::Zero()) *
         simulation::cameraLookingAt(position, centre_t);
}

// The centre of a target's corners.
inline Eigen::Vector3d cornerCentre(const CalibrationTarget& target) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : target.corners()) sum += p;
  return sum / target.cornerCount();
}

struct CornerErrors {
  int matched = 0;
  int not_in_view = 0;  // detected ids the truth does not have in view
  double rms_px = 0.0;
  double max_px = 0.0;
};

inline CornerErrors cornerErrors(const vision::TargetDetection& detection, const simulation::RenderedTarget& truth) {
  CornerErrors errors;
  double sum = 0.0;
  for (int k = 0; k < detection.cornerCount(); ++k) {
    const auto it = std::find(truth.corner_ids.begin(), truth.corner_ids.end(), detection.corner_ids[k]);
    if (it == truth.corner_ids.end()) {
      ++errors.not_in_view;
      continue;
    }
    const double e = (detection.corner_pixels[k] - truth.corner_pixels[it - truth.corner_ids.begin()]).norm();
    sum += e * e;
    errors.max_px = std::max(errors.max_px, e);
    ++errors.matched;
  }
  errors.rms_px = errors.matched ? std::sqrt(sum / errors.matched) : 0.0;
  return errors;
}

// Prints the measured errors, so that the test log holds the numbers.
inline void report(const std::string& view, const CornerErrors& e) {
  std::printf("[ measured ] %-40s corners %4d  rms %.4f px  max %.4f px\n", view.c_str(), e.matched, e.rms_px,
              e.max_px);
}

}  // namespace obscal::test
