// Cost of one measurement-model evaluation with Jacobians, in ns per call: the median over many
// repetitions of a timed batch, so that a scheduler hiccup does not move the number.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "obscal/models/camera_projection.h"
#include "obscal/models/global_pose.h"
#include "obscal/models/relative_pose.h"

namespace {

constexpr int kCallsPerBatch = 2000;
constexpr int kBatches = 201;

// Keeps the optimiser from discarding a result it can prove unused.
template <typename T>
void doNotOptimize(const T& value) {
  asm volatile("" : : "r,m"(value) : "memory");
}

template <typename F>
double medianNsPerCall(F&& call) {
  std::vector<double> ns(kBatches);
  for (int warmup = 0; warmup < kCallsPerBatch; ++warmup) call();
  for (double& t : ns) {
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < kCallsPerBatch; ++i) call();
    t = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start).count() / kCallsPerBatch;
  }
  std::nth_element(ns.begin(), ns.begin() + kBatches / 2, ns.end());
  return ns[kBatches / 2];
}

}  // namespace

int main() {
  using namespace obscal;
  const SE3 T_ab(SO3::Exp(Eigen::Vector3d(0.2, -0.4, 1.0)), Eigen::Vector3d(1.0, 2.0, 3.0));
  const SE3 T_bc(SO3::Exp(Eigen::Vector3d(0.1, 0.0, -0.3)), Eigen::Vector3d(0.3, -0.1, 0.2));
  const BodyTwist twist{Eigen::Vector3d(0.3, -0.2, 0.8), Eigen::Vector3d(1.5, 0.2, -0.1)};
  const double dt_s = 0.004;
  const SE3 measured = predictGlobalPose(T_ab, twist, dt_s, T_bc).plus(Vector6d::Constant(0.01));
  // A landmark 3 m in front of the camera, off its axis.
  const Eigen::Vector3d l_a = (T_ab * T_bc).act(Eigen::Vector3d(0.4, -0.3, 3.0));
  const std::vector<double> intrinsics{458.654, 457.296, 367.215, 248.375};
  const PinholeCamera none(DistortionModel::kNone, intrinsics, {});
  const PinholeCamera radtan(DistortionModel::kRadTan, intrinsics, {-0.28340811, 0.07395907, 0.00019359, 1.76187114e-05});
  const PinholeCamera equidistant(DistortionModel::kEquidistant, intrinsics, {0.0034824, 0.00071503, -0.0020532, 0.00020294});

  std::printf("models_bench: median ns per call over %d batches of %d calls\n", kBatches, kCallsPerBatch);
  std::printf("  %-62s %8.1f\n", "global pose residual + Jacobians (predict + error)", medianNsPerCall([&] {
    GlobalPoseJacobians J;
    Matrix6d J_e_pred;
    const Vector6d e = globalPoseError(measured, predictGlobalPose(T_ab, twist, dt_s, T_bc, &J), &J_e_pred);
    doNotOptimize(e);
    doNotOptimize(J);
    doNotOptimize(J_e_pred);
  }));
  std::printf("  %-62s %8.1f\n", "relative pose residual + Jacobians (predict + error)", medianNsPerCall([&] {
    RelativePoseJacobians J;
    Matrix6d J_e_pred;
    const Vector6d e = relativePoseError(measured, predictRelativePose(T_ab, T_bc, &J), &J_e_pred);
    doNotOptimize(e);
    doNotOptimize(J);
    doNotOptimize(J_e_pred);
  }));
  std::printf("  %-62s %8.1f\n", "camera, normalised projection + Jacobians", medianNsPerCall([&] {
    CameraJacobians J;
    doNotOptimize(predictNormalizedProjection(T_ab, twist, dt_s, T_bc, l_a, &J));
    doNotOptimize(J);
  }));
  const auto pixel = [&](const PinholeCamera& camera) {
    return medianNsPerCall([&] {
      CameraJacobians J;
      doNotOptimize(predictPixel(camera, T_ab, twist, dt_s, T_bc, l_a, &J));
      doNotOptimize(J);
    });
  };
  std::printf("  %-62s %8.1f\n", "camera, pixel + Jacobians, no distortion (closed form)", pixel(none));
  std::printf("  %-62s %8.1f\n", "camera, pixel + Jacobians, radtan (cv::projectPoints)", pixel(radtan));
  std::printf("  %-62s %8.1f\n", "camera, pixel + Jacobians, equidistant (cv::fisheye::projectPoints)",
              pixel(equidistant));
  // Without Jacobians, for comparison: what OpenCV's own call costs for a single point.
  std::printf("  %-62s %8.1f\n", "camera, pixel only, radtan (cv::projectPoints)", medianNsPerCall([&] {
    doNotOptimize(predictPixel(radtan, T_ab, twist, dt_s, T_bc, l_a));
  }));
  std::printf("  %-62s %8.1f\n", "camera, pixel only, equidistant (cv::fisheye::projectPoints)", medianNsPerCall([&] {
    doNotOptimize(predictPixel(equidistant, T_ab, twist, dt_s, T_bc, l_a));
  }));
  return 0;
}
