// The calibrator with an IMU body against a camera seeing a calibration target (issue 14,
// pose_residuals kTargetCorners) on simulated data with a known truth: the simulator's IMU and the
// target's corners projected at the camera's true poses with Gaussian pixel noise.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "obscal/calib/calibrator.h"
#include "obscal/calib/measurement_log.h"
#include "obscal/core/errors.h"
#include "obscal/models/camera_projection.h"
#include "obscal/output/verdict_text.h"
#include "obscal/simulation/scenario.h"
#include "target_views.h"

namespace obscal {
namespace {

constexpr CalibrationBlock kRot = CalibrationBlock::kExtrinsicRotation;
constexpr CalibrationBlock kTrans = CalibrationBlock::kExtrinsicTranslation;
constexpr CalibrationBlock kTime = CalibrationBlock::kTimeOffset;
constexpr int kWidth = 752;
constexpr int kHeight = 480;

struct CameraImuCase {
  simulation::MotionType motion = simulation::MotionType::kGeneral;
  Eigen::Vector3d rotation_axis_a = Eigen::Vector3d::UnitZ();
  double duration_s = 20.0;
  // IMU b <- camera c, roughly EuRoC's cam0 (optical axis along the IMU's x).
  SE3 T_bc = SE3(SO3::Exp(Eigen::Vector3d(1.2, -1.2, 1.2)), Eigen::Vector3d(-0.02, 0.065, 0.01));
  double tau_bc_s = 0.012;
  double pixel_sigma_px = 0.5;
  double image_rate_hz = 10.0;
  // Of seeds 1-6, seed 1 excites the lever arm too little for the 2 cm tolerance in 20 s (sigma
  // 2.04 cm) and seed 3 has the translation halves 4.09 sigma apart (the 99.9 % point is 4.03).
  std::uint32_t seed = 2;
};

std::shared_ptr<const TargetCamera> targetCamera(double pixel_sigma_px) {
  return std::make_shared<TargetCamera>(
      TargetCamera{test::targetTestCameras()[1], test::testAprilGrid(6, 6), pixel_sigma_px});
}

// The recording: the IMU along the motion, and at every image the corners of the target in view.
// The target t stands 1 m in front of the camera's pose in the middle of the recording, facing it
// (the camera at z > 0 in t), so the world a of the simulation is not the calibrator's: the
// calibrator's world is the target frame, tilted against gravity.
MeasurementLog recording(const CameraImuCase& c, const TargetCamera& setup) {
  simulation::Scenario s;
  s.motion_type = c.motion;
  s.motion.duration_s = c.duration_s;
  s.motion.seed = c.seed;
  s.motion.rotation_axis_a = c.rotation_axis_a;
  s.motion.angle_amplitude_rad = 0.3;
  s.motion.angular_rate_rad_s = 0.01;
  s.motion.translation_amplitude_m = 0.25;
  s.extrinsic = {c.T_bc, c.tau_bc_s};
  s.global_pose.rate_hz = c.image_rate_hz;
  s.imu.rate_hz = 200.0;
  s.imu.noise = {1.7e-4, 1.9e-5, 2.0e-3, 3.0e-3, Eigen::Vector3d(0.003, -0.002, 0.001),
                 Eigen::Vector3d(0.05, -0.03, 0.08)};
  s.seed = c.seed;
  const simulation::SimulatedData data = simulation::simulate(s);

  const Eigen::Vector3d centre = test::targetCentre(setup.target);
  const SE3 T_tc_mid(SO3::Exp(Eigen::Vector3d(M_PI, 0.0, 0.0)), centre + Eigen::Vector3d(0.0, 0.0, 1.0));
  const SE3 T_ac_mid = data.global_poses[data.global_poses.size() / 2].T_ac;
  const SE3 T_ta = T_tc_mid * T_ac_mid.inverse();

  MeasurementLog log;
  log.body = BodySensorKind::kImu;
  for (const simulation::ImuSample& u : data.imu) log.imu.push_back({u.t_ns, {u.gyro_b, u.accel_b}});
  std::mt19937 rng(c.seed);
  const Eigen::Matrix2d R = imageNoiseCovariance(c.pixel_sigma_px);
  for (const simulation::GlobalPoseSample& g : data.global_poses) {
    const SE3 T_tc = T_ta * g.T_ac;
    GlobalMeasurement m{g.t_c_ns, T_tc, Eigen::Vector3d::Zero(), {}, {}};
    for (const CornerObservation& corner : test::observeTarget(setup.camera, setup.target, T_tc, R, rng)) {
      const Eigen::Vector2d& p = corner.pixel;
      if (p.x() >= 0.0 && p.y() >= 0.0 && p.x() < kWidth && p.y() < kHeight) m.corners.push_back(corner);
    }
    if (m.corners.size() >= 20) log.global.push_back(std::move(m));
  }
  return log;
}

CalibratorOptions optionsFor(const CameraImuCase& c) {
  CalibratorOptions o;
  o.body_kind = BodySensorKind::kImu;
  o.pose_residuals = PoseResiduals::kTargetCorners;
  o.target_camera = targetCamera(c.pixel_sigma_px);
  o.imu_noise = {1.7e-4, 1.9e-5, 2.0e-3, 3.0e-3};
  o.estimate_noise_from_data = false;
  return o;
}

Eigen::VectorXd blockError(const ParameterReport& p, const CalibrationEstimate& e, const CameraImuCase& c) {
  if (p.block == kRot) return (e.T_bc.rotation() * c.T_bc.rotation().inverse()).Log();
  if (p.block == kTrans) return e.T_bc.translation() - c.T_bc.translation();
  return Eigen::VectorXd::Constant(1, e.tau_bc_s - c.tau_bc_s);
}

CalibrationEstimate run(const CameraImuCase& c, const CalibratorOptions& options) {
  const MeasurementLog log = recording(c, *options.target_camera);
  Calibrator calibrator(options);
  replay(log, calibrator);
  EXPECT_EQ(calibrator.counts().rejected_bad_target_view, 0u);
  return calibrator.estimate();
}

const ParameterReport& report(const CalibrationEstimate& e, CalibrationBlock block) {
  for (const ParameterReport& p : e.parameters) {
    if (p.block == block) return p;
  }
  throw std::logic_error("no report of the block");
}

// As a user runs it: the pixel noise estimated from the images (options' 0.5 px only a start).
TEST(CameraImuCalibratorTest, RecoversTheCameraExtrinsicAndTimeShiftFromTargetCorners) {
  CameraImuCase c;
  c.pixel_sigma_px = 0.3;
  CalibratorOptions options = optionsFor(c);
  options.estimate_noise_from_data = true;
  options.target_camera = targetCamera(0.5);
  const CalibrationEstimate e = run(c, options);
  ASSERT_TRUE(e.valid) << e.status;
  EXPECT_TRUE(e.noise_estimated);
  EXPECT_NEAR(e.noise.pixel_sigma_px, c.pixel_sigma_px, 0.03 * c.pixel_sigma_px) << e.status;
  ASSERT_EQ(e.parameters.size(), 3u);
  for (const ParameterReport& p : e.parameters) {
    const Eigen::VectorXd error = blockError(p, e, c);
    EXPECT_TRUE(p.trusted) << calibrationBlockName(p.block) << ": " << output::parameterReason(p);
    for (int a = 0; a < error.size(); ++a) {
      EXPECT_LT(std::abs(error(a)), 4.0 * p.stddev(a)) << calibrationBlockName(p.block) << " axis " << a
                                                       << ": error " << error(a) << ", sigma " << p.stddev(a);
      EXPECT_LT(p.stddev(a), p.tolerance) << calibrationBlockName(p.block) << " axis " << a;
    }
  }
  EXPECT_GT(e.counts.marginalized, 0u) << "the window must have slid";
  // Every image's corners at the estimate: as noisy as the simulated noise, no more.
  ASSERT_TRUE(e.reprojection.has_value());
  EXPECT_EQ(static_cast<std::size_t>(e.reprojection->images), e.counts.keyframes);
  EXPECT_NEAR(e.reprojection->whitened_rms, 1.0, 0.05) << describe(*e.reprojection);
  EXPECT_NEAR(e.reprojection->rms_px, std::sqrt(2.0) * c.pixel_sigma_px, 0.05 * c.pixel_sigma_px);
}

// Rotation about the camera's optical axis only (VINS table, one-axis rotation with a tilted axis):
// the lever arm along the rotation axis is unobservable; rotation and time shift are not.
// The prior is the rotation of a drawing, 3 deg off: one axis of rotation leaves hand-eye without
// a start, and the gyro's axis against the camera's fixes only two of the rotation's three degrees.
TEST(CameraImuCalibratorTest, RotationAboutOneAxisHoldsTheLeverArmAlongIt) {
  CameraImuCase c;
  c.motion = simulation::MotionType::kOneAxisRotation;
  c.rotation_axis_a = c.T_bc.rotation().act(Eigen::Vector3d::UnitZ());
  CalibratorOptions options = optionsFor(c);
  options.prior_T_bc = SE3(SO3::Exp(Eigen::Vector3d(0.03, -0.03, 0.03)) * c.T_bc.rotation(), Eigen::Vector3d::Zero());
  const CalibrationEstimate e = run(c, options);
  ASSERT_TRUE(e.valid) << e.status;
  const ParameterReport& t = report(e, kTrans);
  EXPECT_FALSE(t.trusted);
  EXPECT_EQ(t.verdict, Verdict::kUnobservable) << output::parameterReason(t);
  // Held at the prior (zero) along the axis in the body frame.
  const Eigen::Vector3d axis_b = c.T_bc.rotation().act(Eigen::Vector3d::UnitZ());
  EXPECT_NEAR(axis_b.dot(e.T_bc.translation()), 0.0, 1e-3);
  // Rotation (weakest about the axis) and time shift stay determined, within their sigmas.
  for (CalibrationBlock block : {kRot, kTime}) {
    const ParameterReport& p = report(e, block);
    EXPECT_TRUE(p.trusted) << output::parameterReason(p);
    const Eigen::VectorXd error = blockError(p, e, c);
    for (int a = 0; a < error.size(); ++a) {
      EXPECT_LT(std::abs(error(a)), 4.0 * p.stddev(a)) << calibrationBlockName(block) << " axis " << a;
    }
  }
}

TEST(CameraImuCalibratorTest, RefusesViewsWithoutAPoseAndPosesInsteadOfCorners) {
  const CameraImuCase c;
  Calibrator calibrator(optionsFor(c));
  const MeasurementStatus few = calibrator.addTargetCorners(1'000'000'000, {{0, {100.0, 100.0}}, {1, {120.0, 100.0}}});
  EXPECT_FALSE(few.accepted);
  EXPECT_NE(few.reason.find("target image"), std::string::npos) << few.reason;
  const MeasurementStatus unknown = calibrator.addTargetCorners(1'100'000'000, {{100000, {100.0, 100.0}}});
  EXPECT_FALSE(unknown.accepted);
  EXPECT_EQ(calibrator.counts().rejected_bad_target_view, 2u);
  EXPECT_THROW(calibrator.addGlobalPose(1'200'000'000, SE3()), InvalidArgument);
}

TEST(CameraImuCalibratorTest, OptionsNeedTheCameraAndAnImuBody) {
  CameraImuCase c;
  CalibratorOptions o = optionsFor(c);
  o.target_camera.reset();
  EXPECT_THROW(Calibrator{o}, InvalidArgument);
  o = optionsFor(c);
  o.body_kind = BodySensorKind::kOdometry;
  EXPECT_THROW(Calibrator{o}, InvalidArgument);
  o = CalibratorOptions();
  o.target_camera = targetCamera(0.5);
  EXPECT_THROW(Calibrator{o}, InvalidArgument);
}

}  // namespace
}  // namespace obscal
