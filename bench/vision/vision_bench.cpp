// Target detection and rendering times for 752 x 480 images (EuRoC's cam0 with its radtan
// distortion): Kalibr's 6 x 6 AprilGrid and a 7 x 6 checkerboard, median ms per image over views
// from several poses; the ratio printed is detection time over the render time of the same image
// (a baseline in the same process), and libapriltag's quad_decimate 2 is timed beside the default 1.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "obscal/simulation/target_renderer.h"
#include "obscal/vision/target_detector.h"

namespace {

using namespace obscal;

double medianOf(std::vector<double> values) {
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

template <typename F>
double milliseconds(F&& work) {
  const auto start = std::chrono::steady_clock::now();
  work();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

SE3 view(const CalibrationTarget& target, double distance, double tilt_deg, double roll_deg) {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : target.corners()) centre += p;
  centre /= target.cornerCount();
  const double tilt = tilt_deg * M_PI / 180.0;
  return SE3(SO3::Exp(Eigen::Vector3d(0.0, 0.0, roll_deg * M_PI / 180.0)), Eigen::Vector3d::Zero()) *
         simulation::cameraLookingAt(centre + distance * Eigen::Vector3d(std::sin(tilt), 0.0, std::cos(tilt)), centre);
}

void bench(const char* name, const CalibrationTarget& target, double distance,
           const vision::TargetDetectorOptions& options = {}) {
  const PinholeCamera camera(DistortionModel::kRadTan, {458.654, 457.296, 367.215, 248.375},
                             {-0.28340811, 0.07395907, 0.00019359, 1.76187114e-05});
  std::unique_ptr<simulation::TargetRenderer> renderer;
  const double construct_ms =
      milliseconds([&] { renderer = std::make_unique<simulation::TargetRenderer>(target, camera, 752, 480); });
  vision::TargetDetector detector(target, options);
  std::vector<double> render_ms, detect_ms;
  int accepted = 0, corners = 0;
  simulation::ImageDegradation noise;
  noise.noise_sigma_grey = 2.0;
  for (int k = 0; k < 12; ++k) {
    simulation::RenderedTarget rendered;
    render_ms.push_back(milliseconds([&] {
      rendered = renderer->render(view(target, distance * (1.0 + 0.05 * (k % 4)), 10.0 * (k % 5), 15.0 * k), noise);
    }));
    vision::TargetDetection detection;
    detect_ms.push_back(milliseconds([&] { detection = detector.detect(rendered.image); }));
    accepted += detection.accepted();
    corners += detection.cornerCount();
  }
  const double render = medianOf(render_ms), detect = medianOf(detect_ms);
  std::printf("  %-26s detect %7.2f ms/image  render %7.2f ms/image (4 x 4 samples)  detect/render %.2f  "
              "renderer setup %.0f ms  accepted %d/12, %.1f corners/image\n",
              name, detect, render, detect / render, construct_ms, accepted, static_cast<double>(corners) / 12);
}

}  // namespace

int main() {
  std::printf("vision_bench: 752 x 480, radtan, median over 12 poses, grey noise sigma 2\n");
  bench("aprilgrid 6x6 (88 mm)", CalibrationTarget::aprilGrid({6, 6, 0.088, 0.3}), 1.2);
  vision::TargetDetectorOptions decimated;
  decimated.quad_decimate = 2.0;
  bench("aprilgrid, quad_decimate 2", CalibrationTarget::aprilGrid({6, 6, 0.088, 0.3}), 1.2, decimated);
  bench("checkerboard 7x6 (60 mm)", CalibrationTarget::checkerboard({7, 6, 0.06, 0.06}), 1.0);
  return 0;
}
