// camera_cost_bench: the cost of the camera pieces of issue 14, per camera model:
//   - TargetCornersAtVelocityCost::Evaluate with all four Jacobians, ns per corner, against
//     predictPixel with Jacobians per corner in the same process (the model it is built on);
//   - estimateTargetPose (IPPE + refinement + covariance), microseconds per image.
// On a 6 x 6 AprilGrid (144 corners) at 1.2 m, 30 deg oblique. Not a test: run the Release build.
// The number printed is the median over 51 timed batches, so that a scheduler hiccup does not move it.
#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <random>
#include <vector>

#include "obscal/calib/target_corners_cost.h"
#include "obscal/core/ceres_manifolds.h"
#include "obscal/initialization/target_pose.h"
#include "obscal/models/camera_projection.h"
#include "target_views.h"

namespace {

constexpr int kBatches = 51;

// Median seconds of one batch of `repetitions` calls of f.
template <typename F>
double medianBatchSeconds(int repetitions, F&& f) {
  std::vector<double> seconds;
  for (int b = 0; b < kBatches; ++b) {
    const auto start = std::chrono::steady_clock::now();
    for (int r = 0; r < repetitions; ++r) f();
    seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::nth_element(seconds.begin(), seconds.begin() + kBatches / 2, seconds.end());
  return seconds[kBatches / 2];
}

}  // namespace

int main() {
  using namespace obscal;
  const CalibrationTarget target = test::testAprilGrid(6, 6);
  const SE3 T_tc = test::cameraLookingAtTarget(target, 1.2, Eigen::Vector3d(0.5, 0.1, 0.2));
  std::mt19937 rng(14);
  std::printf("camera_cost_bench: 6 x 6 AprilGrid, median of %d batches\n", kBatches);
  std::printf("  %-12s %8s %14s %14s %8s %16s\n", "model", "corners", "cost ns/corner", "pixel ns/corner", "ratio",
              "target pose us");
  for (const PinholeCamera& camera : test::targetTestCameras()) {
    const Eigen::Matrix2d R = imageNoiseCovariance(0.3);
    const std::vector<CornerObservation> corners = test::observeTarget(camera, target, T_tc, R, rng);
    const int n = static_cast<int>(corners.size());
    // The keyframe 3 ms before the image, moving, so that the shift is exercised.
    const Eigen::Vector3d omega(0.4, -0.6, 0.3), v(0.3, 0.2, -0.1);
    const TargetCornersAtVelocityCost cost(camera, target, corners, R, omega, 3'000'000, 0);
    std::array<double, 7> x_ab{}, x_bc{};
    toParameters(T_tc, x_ab.data());
    toParameters(SE3(), x_bc.data());
    const double tau = 0.0;
    const double* blocks[] = {x_ab.data(), v.data(), x_bc.data(), &tau};
    std::vector<double> residuals(2 * n), J0(2 * n * 7), J1(2 * n * 3), J2(2 * n * 7), J3(2 * n);
    double* jacobians[] = {J0.data(), J1.data(), J2.data(), J3.data()};
    const int repetitions = 20;
    const double cost_s = medianBatchSeconds(repetitions, [&] { cost.Evaluate(blocks, residuals.data(), jacobians); });
    const BodyTwist twist{omega, T_tc.rotation().inverse().act(v)};
    double sink = 0.0;
    const double pixel_s = medianBatchSeconds(repetitions, [&] {
      for (const CornerObservation& c : corners) {
        CameraJacobians J;
        sink += predictPixel(camera, T_tc, twist, 0.003, SE3(), target.corner(c.id), &J)->x() + J.J_y_dt.x();
      }
    });
    TargetPoseOptions options;
    options.pixel_sigma_px = 0.3;
    const double pose_s = medianBatchSeconds(1, [&] { sink += estimateTargetPose(corners, target, camera, options).rms_px; });
    const double per_corner = 1e9 / (repetitions * n);
    std::printf("  %-12s %8d %14.0f %14.0f %8.2f %16.0f\n", kalibrName(camera.model()), n, cost_s * per_corner,
                pixel_s * per_corner, cost_s / pixel_s, pose_s * 1e6);
    if (sink == 42.0) std::printf(" ");  // keeps the baseline's results alive
  }
  return 0;
}
