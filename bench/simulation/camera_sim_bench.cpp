// Camera-IMU recordings (camera_imu_scenario.h): milliseconds per rendered frame (median over
// frames of the target wave) at EuRoC's 752 x 480 with supersampling 4 and at 376 x 240 with
// supersampling 2, each with the default motion blur (up to 9 renders per frame) and, as the baseline in
// the same process, without (the printed ratio); and the RMS of the detected corners against the
// rendered truth over the same frames (AprilGrid and checkerboard).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "obscal/simulation/camera_imu_scenario.h"
#include "obscal/vision/target_detector.h"

namespace {

using namespace obscal;
using namespace obscal::simulation;

double medianOf(std::vector<double> values) {
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

struct Result {
  double render_ms = 0.0;
  double rms_px = 0.0;
  int corners = 0;
  int accepted = 0;
  double blur_renders = 0.0;  // mean renders per frame
};

Result run(const CalibrationTarget& target, double scale, int supersampling, double exposure_s, bool detect) {
  constexpr int kFrames = 12;
  CameraImuOptions options;
  options.motion.duration_s = 30.0;
  options.camera = scaledCamera(eurocCam0(), scale);
  options.render.supersampling = supersampling;
  options.exposure_s = exposure_s;
  options.target = target;
  const CameraImuRecording recording = simulateCameraImu(options);
  vision::TargetDetector detector(target);
  std::vector<double> ms;
  Result result;
  double squared = 0.0;
  for (int k = 0; k < kFrames; ++k) {
    const std::size_t i = static_cast<std::size_t>(k) * recording.frameCount() / kFrames;
    const auto start = std::chrono::steady_clock::now();
    const CameraFrame frame = recording.frame(i);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    result.blur_renders += static_cast<double>(frame.blur_samples) / kFrames;
    if (!detect) continue;
    const vision::TargetDetection detection = detector.detect(frame.rendered.image);
    result.accepted += detection.accepted();
    for (int c = 0; c < detection.cornerCount(); ++c) {
      const auto& ids = frame.rendered.corner_ids;
      const auto it = std::find(ids.begin(), ids.end(), detection.corner_ids[static_cast<std::size_t>(c)]);
      if (it == ids.end()) continue;
      squared += (detection.corner_pixels[static_cast<std::size_t>(c)] -
                  frame.rendered.corner_pixels[static_cast<std::size_t>(it - ids.begin())])
                     .squaredNorm();
      ++result.corners;
    }
  }
  result.render_ms = medianOf(ms);
  result.rms_px = std::sqrt(squared / std::max(result.corners, 1));
  return result;
}

}  // namespace

int main() {
  struct Size {
    double scale;
    int supersampling;
  };
  for (const Size size : {Size{1.0, 4}, Size{0.5, 2}}) {
    for (const bool aprilgrid : {true, false}) {
      const CalibrationTarget target = aprilgrid ? kalibrAprilGrid() : defaultCheckerboard();
      const Result sharp = run(target, size.scale, size.supersampling, 0.0, false);
      const Result blurred = run(target, size.scale, size.supersampling, 0.004, true);
      std::printf("%-12s %3dx%3d n=%d: render %7.1f ms/frame with 4 ms blur (%.1f renders), %6.1f ms without "
                  "(ratio %.1f); detection %2d/12 frames, %4d corners, RMS %.3f px vs truth\n",
                  aprilgrid ? "aprilgrid" : "checkerboard", static_cast<int>(752 * size.scale),
                  static_cast<int>(480 * size.scale), size.supersampling, blurred.render_ms, blurred.blur_renders, sharp.render_ms,
                  blurred.render_ms / sharp.render_ms, blurred.accepted, blurred.corners, blurred.rms_px);
    }
  }
  return 0;
}
