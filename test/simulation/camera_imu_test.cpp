// Simulated camera-IMU recordings (camera_imu_scenario.h): the IMU stream is the exact derivative
// of the camera poses, the target stays in view for a whole minute, the degenerate variant turns
// about one axis only, and rendered frames are detected where the truth says the corners are.
#include "obscal/simulation/camera_imu_scenario.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "obscal/core/errors.h"
#include "obscal/stm/imu_preintegration.h"
#include "obscal/vision/target_detector.h"

namespace obscal {
namespace simulation {
namespace {

// Small, cheap images for the tests that need no pixels.
CameraImuOptions quarterOptions(double duration_s, bool one_axis) {
  CameraImuOptions options;
  options.motion.duration_s = duration_s;
  options.motion.one_axis = one_axis;
  options.camera = scaledCamera(eurocCam0(), 0.5);
  options.render.supersampling = 1;
  options.seed = 5;
  return options;
}

TEST(CameraImuScenarioTest, ScaledCameraKeepsTheLensAndHalvesTheImage) {
  const SimulatedCamera half = scaledCamera(eurocCam0(), 0.5);
  EXPECT_EQ(half.width, 376);
  EXPECT_EQ(half.height, 240);
  // The same ray lands on the same spot of the sensor: pixel edges scale, so (u + 1/2) halves.
  const Eigen::Vector3d p_c(0.31, -0.2, 1.0);
  const Eigen::Vector2d full = *eurocCam0().camera.project(p_c);
  const Eigen::Vector2d small = *half.camera.project(p_c);
  EXPECT_LT(((full + Eigen::Vector2d::Constant(0.5)) * 0.5 - (small + Eigen::Vector2d::Constant(0.5))).norm(), 1e-9);
  EXPECT_THROW(scaledCamera(eurocCam0(), 0.3), InvalidArgument);
}

// The camera poses are those of the target wave through T_bc: frame i's T_tc is the body pose at
// t_c + tau times T_bc, whatever the time offset, and the derivatives are exact.
TEST(CameraImuScenarioTest, IntegratedImuReproducesTheCameraPoseChange) {
  CameraImuOptions options = quarterOptions(3.0, false);
  options.imu.rate_hz = 1000.0;  // frame body times t_c + 5 ms fall on the IMU's 1 ms grid
  options.imu.noise = ImuNoise();
  const CameraImuRecording recording = simulateCameraImu(options);
  const SE3& T_bc = options.extrinsic.T_bc;
  const double tau = options.extrinsic.tau_bc_s;
  const std::vector<ImuSample>& imu = recording.imu();
  const Eigen::Vector3d g_a(0.0, 0.0, -kStandardGravity);

  // Frames 10 and 30: one second apart.
  const CameraFramePose first = recording.framePose(10), last = recording.framePose(30);
  const Timestamp t_i = first.t_c_ns + fromSeconds(tau), t_j = last.t_c_ns + fromSeconds(tau);
  ImuPreintegration preintegration(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), ImuNoiseDensities());
  // Each interval held at the mean of its two end samples: second order, 1e-7 over a second at 1 kHz.
  for (std::size_t k = 0; k + 1 < imu.size(); ++k) {
    if (imu[k].t_ns < t_i || imu[k + 1].t_ns > t_j) continue;
    obscal::ImuSample mean;
    mean.gyro = 0.5 * (imu[k].gyro_b + imu[k + 1].gyro_b);
    mean.accel = 0.5 * (imu[k].accel_b + imu[k + 1].accel_b);
    preintegration.integrate(mean, toSeconds(imu[k + 1].t_ns - imu[k].t_ns));
  }
  ASSERT_NEAR(preintegration.duration_s(), 1.0, 1e-9);

  // The body's start state from the camera pose (position, attitude) and the motion (velocity).
  const SE3 T_ab_i = first.T_tc * T_bc.inverse();
  const SE3 T_ab_j = last.T_tc * T_bc.inverse();
  ImuState x_i;
  x_i.X_ab = SE23(T_ab_i.rotation(), recording.motion().stateAt(t_i).v_ba_a, T_ab_i.translation());
  const ImuState x_j = preintegration.predict(x_i, g_a);
  const double rotation_error = (x_j.C_ab().inverse() * T_ab_j.rotation()).Log().norm();
  const double position_error = (x_j.r_ba_a() - T_ab_j.translation()).norm();
  std::printf("[ measured ] IMU vs camera poses over 1 s: rotation %.2e rad, position %.2e m\n", rotation_error,
              position_error);
  EXPECT_LT(rotation_error, 1e-5);
  EXPECT_LT(position_error, 1e-5);
  // The rig really moves: a wrong derivative could not hide in a still second.
  EXPECT_GT((T_ab_i.inverse() * T_ab_j).rotation().Log().norm(), 0.05);
  EXPECT_GT((T_ab_j.translation() - T_ab_i.translation()).norm(), 0.02);
}

TEST(CameraImuScenarioTest, TargetMotionDerivativesMatchCentralDifferences) {
  for (const bool one_axis : {false, true}) {
    const CameraImuRecording recording = simulateCameraImu(quarterOptions(20.0, one_axis));
    const Motion& motion = recording.motion();
    constexpr double h = 1e-4;
    for (const double s : {0.5, 7.3, 15.0}) {
      const KinematicState x = motion.stateAt(motion.startTime(), s);
      const KinematicState before = motion.stateAt(motion.startTime(), s - h);
      const KinematicState after = motion.stateAt(motion.startTime(), s + h);
      const Eigen::Vector3d omega_fd = (before.T_ab.rotation().inverse() * after.T_ab.rotation()).Log() / (2.0 * h);
      EXPECT_LT((omega_fd - x.omega_ba_b).norm(), 1e-6) << "one_axis " << one_axis << " s " << s;
      EXPECT_LT(((after.omega_ba_b - before.omega_ba_b) / (2.0 * h) - x.alpha_ba_b).norm(), 1e-5);
      EXPECT_LT(((after.T_ab.translation() - before.T_ab.translation()) / (2.0 * h) - x.v_ba_a).norm(), 1e-6);
      EXPECT_LT(((after.v_ba_a - before.v_ba_a) / (2.0 * h) - x.a_ba_a).norm(), 1e-5);
    }
  }
}

struct WaveStatistics {
  double min_fraction_in_view = 1.0;
  Eigen::Vector3d min_angular_extent = Eigen::Vector3d::Zero();  // eigenvalues of sum omega omega^T / n
  Eigen::Vector3d position_range_m = Eigen::Vector3d::Zero();
  double min_distance_m = 1e9, max_distance_m = 0.0;
  double max_omega_direction_change = 0.0;  // largest |omega x omega0| / |omega| |omega0| (rotating samples)
};

WaveStatistics waveStatistics(const CameraImuRecording& recording) {
  WaveStatistics stats;
  const int corners = recording.options().target.cornerCount();
  Eigen::Vector3d low = Eigen::Vector3d::Constant(1e9), high = -low;
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  Eigen::Vector3d omega0 = Eigen::Vector3d::Zero();
  std::vector<int> ids;
  std::vector<Eigen::Vector2d> pixels;
  for (std::size_t i = 0; i < recording.frameCount(); ++i) {
    recording.cornersInView(i, &ids, &pixels);
    stats.min_fraction_in_view = std::min(stats.min_fraction_in_view, static_cast<double>(ids.size()) / corners);
    const CameraFramePose pose = recording.framePose(i);
    const Eigen::Vector3d r = pose.T_tc.translation();
    low = low.cwiseMin(r);
    high = high.cwiseMax(r);
    stats.min_distance_m = std::min(stats.min_distance_m, r.z());
    stats.max_distance_m = std::max(stats.max_distance_m, r.z());
  }
  for (const ImuSample& sample : recording.imu()) {
    const Eigen::Vector3d& omega = sample.gyro_b;  // noise-free in these tests
    scatter += omega * omega.transpose();
    if (omega.norm() < 0.05) continue;
    if (omega0.isZero()) omega0 = omega;
    stats.max_omega_direction_change =
        std::max(stats.max_omega_direction_change, omega.cross(omega0).norm() / (omega.norm() * omega0.norm()));
  }
  stats.min_angular_extent =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter / static_cast<double>(recording.imu().size()))
          .eigenvalues();
  stats.position_range_m = high - low;
  return stats;
}

// A minute of the wave keeps 70 % of the corners in view in every frame while turning about all
// three axes and moving some decimetres on all three; the one-axis variant as well, turning about
// one axis and moving at least a decimetre on every axis.
TEST(CameraImuScenarioTest, TargetStaysInViewForAMinuteOfBothMotions) {
  for (const bool one_axis : {false, true}) {
    CameraImuOptions options = quarterOptions(60.0, one_axis);
    options.imu.noise = ImuNoise();
    const CameraImuRecording recording = simulateCameraImu(options);
    ASSERT_EQ(recording.frameCount(), 1200u);
    const WaveStatistics stats = waveStatistics(recording);
    std::printf("[ measured ] %s: min corners in view %.0f %%, angular rate RMS per axis %.3f %.3f %.3f rad/s, "
                "position range %.2f %.2f %.2f m, distance %.2f-%.2f m, omega direction change %.1e\n",
                one_axis ? "one-axis" : "wave", 100.0 * stats.min_fraction_in_view,
                std::sqrt(std::max(0.0, stats.min_angular_extent[0])),
                std::sqrt(std::max(0.0, stats.min_angular_extent[1])), std::sqrt(stats.min_angular_extent[2]), stats.position_range_m.x(), stats.position_range_m.y(),
                stats.position_range_m.z(), stats.min_distance_m, stats.max_distance_m,
                stats.max_omega_direction_change);
    EXPECT_GE(stats.min_fraction_in_view, 0.7);
    EXPECT_GT(stats.min_distance_m, 0.6);
    EXPECT_LT(stats.max_distance_m, 1.2);
    // Sideways the one-axis camera only wanders (+-wander_amplitude_m); the wave's tilts swing it further.
    EXPECT_GT(stats.position_range_m.minCoeff(), 0.1);
    if (one_axis) {
      // Rotation about one body axis only: the angular velocity keeps its direction (up to sign).
      EXPECT_LT(stats.max_omega_direction_change, 1e-9);
      EXPECT_LT(stats.min_angular_extent[1], 1e-18);
      EXPECT_GT(stats.min_angular_extent[2], 0.01);
    } else {
      EXPECT_GT(stats.max_omega_direction_change, 0.5);
      EXPECT_GT(stats.min_angular_extent[0], 0.01);  // at least 0.1 rad/s RMS about the weakest axis
      EXPECT_GT(stats.position_range_m.minCoeff(), 0.3);
    }
  }
}

TEST(CameraImuScenarioTest, FramesAreRegularInCameraTimeAndReproducible) {
  const CameraImuRecording recording = simulateCameraImu(quarterOptions(1.0, false));
  const std::vector<Timestamp>& t = recording.frameTimes();
  ASSERT_EQ(t.size(), 20u);  // body times t_c + 5 ms within 1 s: t_c = 0, 50 ms, ..., 950 ms
  for (std::size_t i = 1; i < t.size(); ++i) EXPECT_EQ(t[i] - t[i - 1], 50'000'000);
  const CameraFrame a = recording.frame(7), b = recording.frame(7), c = recording.frame(8);
  EXPECT_EQ(cv::norm(a.rendered.image, b.rendered.image, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(a.rendered.image, c.rendered.image, cv::NORM_INF), 0.0);
  EXPECT_THROW(recording.frame(20), OutOfRange);
  CameraImuOptions bad = quarterOptions(1.0, false);
  bad.exposure_s = -1.0;
  EXPECT_THROW(simulateCameraImu(bad), InvalidArgument);
  bad = quarterOptions(1.0, false);
  bad.motion.distance_amplitude_m = 2.0;
  EXPECT_THROW(simulateCameraImu(bad), InvalidArgument);
}

// Detection on rendered frames (noise, motion blur) finds the corners where the truth has them.
void expectDetectedAtTruth(const CalibrationTarget& target, double scale, double max_rms_px) {
  CameraImuOptions options;
  options.motion.duration_s = 10.0;
  options.camera = scaledCamera(eurocCam0(), scale);
  options.target = target;
  options.seed = 3;
  const CameraImuRecording recording = simulateCameraImu(options);
  vision::TargetDetector detector(target);
  double squared = 0.0;
  int matched = 0, frames_detected = 0;
  for (const std::size_t i : {15u, 60u, 110u, 170u}) {
    const CameraFrame frame = recording.frame(i);
    const vision::TargetDetection detection = detector.detect(frame.rendered.image);
    if (!detection.accepted()) continue;
    ++frames_detected;
    for (int k = 0; k < detection.cornerCount(); ++k) {
      const auto it = std::find(frame.rendered.corner_ids.begin(), frame.rendered.corner_ids.end(),
                                detection.corner_ids[static_cast<std::size_t>(k)]);
      ASSERT_NE(it, frame.rendered.corner_ids.end()) << "detected a corner that is not in view";
      const Eigen::Vector2d& truth =
          frame.rendered.corner_pixels[static_cast<std::size_t>(it - frame.rendered.corner_ids.begin())];
      squared += (detection.corner_pixels[static_cast<std::size_t>(k)] - truth).squaredNorm();
      ++matched;
    }
  }
  const double rms = std::sqrt(squared / std::max(matched, 1));
  std::printf("[ measured ] %s at %dx%d: %d of 4 frames detected, %d corners, RMS %.3f px vs truth\n",
              kalibrName(target.kind()), options.camera.width, options.camera.height, frames_detected, matched, rms);
  EXPECT_GE(frames_detected, 3);
  EXPECT_GE(matched, 3 * target.cornerCount() / 2);
  EXPECT_LT(rms, max_rms_px);
}

TEST(CameraImuDetectionTest, AprilGridCornersAreDetectedAtTheTruth) { expectDetectedAtTruth(kalibrAprilGrid(), 0.5, 0.2); }

TEST(CameraImuDetectionTest, CheckerboardCornersAreDetectedAtTheTruth) {
  expectDetectedAtTruth(defaultCheckerboard(), 0.5, 0.2);
}

}  // namespace
}  // namespace simulation
}  // namespace obscal
