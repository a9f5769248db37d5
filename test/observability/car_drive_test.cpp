// Issue 10: a car drive (one dominant yaw axis, roll and pitch of 0.3 deg) against a global pose
// sensor and against GPS. With exact odometry the degeneracy check calls the lever arm along the yaw
// axis observable at a few millimetres; with the odometry's random walk modelled (the calibrator's
// default levels, pose_sensor_systems.h (D76)) it is weakly observable, and the standard deviations
// the check reports match the calibrator's own posterior on simulated streams of that drive within a
// factor of 2. A general 3-D motion stays observable with the noise modelled.
#include <cmath>
#include <iostream>
#include <random>

#include <gtest/gtest.h>

#include "obscal/calib/calibrator.h"
#include "obscal/calib/measurement_log.h"
#include "obscal/observability/degeneracy_check.h"

namespace obscal::test {
namespace {

constexpr double kDegree = M_PI / 180.0;
constexpr double kDurationS = 60.0;
constexpr double kGlobalRateHz = 10.0;
constexpr int kLocalPerGlobal = 5;  // odometry at 50 Hz
const Timestamp kStart = 1'700'000'000LL * kNanosecondsPerSecond;

// A closed-form drive: planar path at 8-11 m/s (about 600 m in 60 s, the world origin near its
// middle) with the heading along the velocity (no side slip), roll and pitch sinusoids of
// `tilt_rad`. With `general`, large attitude and height changes instead.
// Where the origin is does not matter any more: the calibrator's Schur ridge was relative to the
// largest diagonal entry and acted as an attitude prior of about 1/|r| per keyframe (3 km away its
// roll sigma shrank 10x); it is now relative to each entry (core/schur_complement.h).
struct Drive {
  double tilt_rad = 0.3 * kDegree;
  bool general = false;

  Eigen::Vector3d velocity(double s) const {
    Eigen::Vector3d v(8.0 + 3.0 * std::cos(0.1 * s), 2.0 * std::cos(0.05 * s) + 1.5 * std::cos(0.3 * s), 0.0);
    if (general) v.z() = 1.2 * std::cos(0.4 * s);
    return v;
  }
  Eigen::Vector3d position(double s) const {
    Eigen::Vector3d r(8.0 * s + 30.0 * std::sin(0.1 * s) - 300.0, 40.0 * std::sin(0.05 * s) + 5.0 * std::sin(0.3 * s),
                      0.0);
    if (general) r.z() = 3.0 * std::sin(0.4 * s);
    return r;
  }
  SO3 rotation(double s) const {
    const Eigen::Vector3d v = velocity(s);
    const double yaw = std::atan2(v.y(), v.x());
    const double amplitude = general ? 25.0 * kDegree : tilt_rad;
    const double roll = amplitude * std::sin(0.7 * s + 0.3);
    const double pitch = amplitude * std::sin(0.45 * s + 1.1);
    return SO3::Exp(yaw * Eigen::Vector3d::UnitZ()) * SO3::Exp(pitch * Eigen::Vector3d::UnitY()) *
           SO3::Exp(roll * Eigen::Vector3d::UnitX());
  }
  SE3 pose(double s) const { return SE3(rotation(s), position(s)); }
  // The body twist; the rate by a central difference of the closed form (error ~1e-9 rad/s).
  MotionSample sample(double s) const {
    constexpr double h = 1e-4;
    MotionSample m;
    m.t_ns = kStart + fromSeconds(s);
    m.T_ab = pose(s);
    m.twist.omega_ba_b = (rotation(s - h).inverse() * rotation(s + h)).Log() / (2.0 * h);
    m.twist.v_ba_b = rotation(s).matrix().transpose() * velocity(s);
    return m;
  }
  // The samples of the degeneracy check: one per global measurement.
  std::vector<MotionSample> window(double rate_hz = kGlobalRateHz) const {
    std::vector<MotionSample> w;
    for (int j = 0; j <= static_cast<int>(kDurationS * rate_hz); ++j) w.push_back(sample(j / rate_hz));
    return w;
  }
};

// The calibrator's defaults (CalibratorOptions): the truth of the simulated streams.
struct Noise {
  double local_rotation = CalibratorOptions().local_rotation_noise_rad_per_sqrt_s;
  double local_translation = CalibratorOptions().local_translation_noise_m_per_sqrt_s;
  double global_rotation = CalibratorOptions().global_rotation_noise_rad;
  double global_translation = CalibratorOptions().global_translation_noise_m;
};

const SE3 kTbc(SO3::Exp(Eigen::Vector3d(0.05, -0.1, 0.3)), Eigen::Vector3d(0.8, -0.3, 1.2));

DegeneracyOptions degeneracyOptions(bool position_sensor, bool model_odometry, const Noise& noise) {
  DegeneracyOptions o;
  o.configuration = position_sensor ? SensorConfiguration::kGlobalPosition : SensorConfiguration::kGlobalPose;
  o.T_bc = kTbc;
  o.pose_noise = {noise.global_rotation, noise.global_translation};
  o.position_sigma_m = noise.global_translation;
  // The calibrator's model: a random walk, and the odometry's scale unknown (its default).
  if (model_odometry) o.odometry_noise = {noise.local_rotation, noise.local_translation, true};
  return o;
}

const CalibrationBlockReport& block(const WindowReport& r, CalibrationBlock b) {
  const CalibrationBlockReport* found = r.analysis.findBlock(b);
  if (found == nullptr) throw std::logic_error("missing block");
  return *found;
}

// The streams: odometry (in the world frame) as the calibrator's random walk, every increment
// perturbed by N(0, q^2 dt) in relativePoseError's split form; global poses or positions with white
// noise at the global rate, at the odometry's stamps (time offset 0).
MeasurementLog simulateStreams(const Drive& drive, bool position_sensor, const Noise& noise, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  const auto gaussian3 = [&](double sigma) { return Eigen::Vector3d(sigma * n01(rng), sigma * n01(rng), sigma * n01(rng)); };
  MeasurementLog log;
  log.sensor = position_sensor ? GlobalSensorKind::kPosition : GlobalSensorKind::kPose;
  const double dt = 1.0 / (kGlobalRateHz * kLocalPerGlobal);
  const int local_count = static_cast<int>(kDurationS * kGlobalRateHz) * kLocalPerGlobal;
  SE3 odometry = drive.pose(0.0);
  for (int i = 0; i <= local_count; ++i) {
    const double s = i * dt;
    if (i > 0) {
      const SE3 increment = drive.pose(s - dt).inverse() * drive.pose(s);
      Vector6d e;
      e << gaussian3(noise.local_rotation * std::sqrt(dt)), gaussian3(noise.local_translation * std::sqrt(dt));
      odometry = odometry * increment.plus(e);
    }
    log.local.push_back({kStart + fromSeconds(s), odometry});
    if (i % kLocalPerGlobal != 0) continue;
    const SE3 T_ac = drive.pose(s) * kTbc;
    const Eigen::Vector3d r = T_ac.translation() + gaussian3(noise.global_translation);
    if (position_sensor) {
      log.global.push_back({kStart + fromSeconds(s), SE3(), drive.pose(s).act(kTbc.translation()) +
                                                                 gaussian3(noise.global_translation), {}});
    } else {
      log.global.push_back(
          {kStart + fromSeconds(s), SE3(SO3::Exp(gaussian3(noise.global_rotation)) * T_ac.rotation(), r),
           Eigen::Vector3d::Zero(), {}});
    }
  }
  return log;
}

// The calibrator with the true noise fixed, started at the truth (its initialisation is not what is
// compared), without the split-half check; the motion-classification tolerance is tiny so that the
// gate holds no direction at the prior and the covariance is the full posterior (the tolerances
// change nothing else in the covariance).
CalibrationEstimate calibrate(const MeasurementLog& log, const Noise& noise) {
  CalibratorOptions o;
  o.global_kind = log.sensor;
  o.prior_T_bc = log.sensor == GlobalSensorKind::kPosition ? SE3(SO3(), kTbc.translation()) : kTbc;
  o.initialise_from_data = false;
  o.estimate_noise_from_data = false;
  o.consistency_check = false;
  o.local_rotation_noise_rad_per_sqrt_s = noise.local_rotation;
  o.local_translation_noise_m_per_sqrt_s = noise.local_translation;
  o.global_rotation_noise_rad = noise.global_rotation;
  o.global_translation_noise_m = noise.global_translation;
  o.odometry_translation_frame = CalibratorOptions::TranslationFrame::kSameAsAttitude;
  o.tolerances.rotation_rad = 1e-5;
  Calibrator calibrator(o);
  replay(log, calibrator);
  return calibrator.estimate();
}

class CarDriveTest : public ::testing::TestWithParam<bool> {};  // true: GPS (B), false: pose sensor (A)

// What issue 10 reports, on a log whose global sensor measures at 100 Hz: with exact odometry every
// one of the 6000 samples adds independent information and the height of the lever arm comes out
// "observable" at about a centimetre; with the random walk it is weak, the horizontal axes are not.
TEST_P(CarDriveTest, LeverArmAlongTheYawAxisIsWeakWithOdometryNoise) {
  const bool gps = GetParam();
  const Noise noise;
  const std::vector<MotionSample> window = Drive().window(100.0);
  const WindowReport exact = checkWindow(window, degeneracyOptions(gps, false, noise));
  const WindowReport noisy = checkWindow(window, degeneracyOptions(gps, true, noise));
  const CalibrationBlockReport& t_exact = block(exact, CalibrationBlock::kExtrinsicTranslation);
  const CalibrationBlockReport& t_noisy = block(noisy, CalibrationBlock::kExtrinsicTranslation);
  std::cout << "lever arm sd exact " << t_exact.standard_deviation.transpose() << " m, with odometry noise "
            << t_noisy.standard_deviation.transpose() << " m\n";
  const double tolerance = ParameterTolerances().translation_m;
  EXPECT_EQ(t_exact.verdict, Verdict::kObservable);
  EXPECT_LT(t_exact.standard_deviation.maxCoeff(), tolerance);
  EXPECT_EQ(t_noisy.verdict, Verdict::kWeaklyObservable);
  EXPECT_GT(t_noisy.standard_deviation.z(), 2.0 * tolerance);
  ASSERT_FALSE(t_noisy.weak_directions.empty());
  EXPECT_GT(std::abs(t_noisy.weak_directions.front().direction.z()), 0.9);
  // Nothing becomes unobservable: the noise changes no structural direction.
  EXPECT_EQ(noisy.analysis.nullity, exact.analysis.nullity);
}

// The check's standard deviations against the calibrator's posterior on streams of the same drive
// (the calibrator's keyframes are the check's samples). For GPS the drive tilts by 2 deg: at 0.3 deg
// the calibrator's gate, whose motion tolerance for a position sensor grows with the odometry's
// rotation drift (1.8 deg over 60 s), holds the lever arm at the prior and reports no covariance
// for it to compare with.
TEST_P(CarDriveTest, StandardDeviationsMatchTheCalibratorsPosterior) {
  const bool gps = GetParam();
  Drive drive;
  if (gps) drive.tilt_rad = 2.0 * kDegree;
  const Noise noise;
  const WindowReport check = checkWindow(drive.window(), degeneracyOptions(gps, true, noise));
  if (!gps) {
    // At 0.3 deg and 10 Hz, the height is weak in the check and in the calibrator alike.
    EXPECT_GT(block(check, CalibrationBlock::kExtrinsicTranslation).standard_deviation.z(),
              ParameterTolerances().translation_m);
  }
  const CalibrationEstimate estimate = calibrate(simulateStreams(drive, gps, noise, 11), noise);
  ASSERT_TRUE(estimate.valid) << estimate.status;
  for (const CalibrationBlock b : allCalibrationBlocks()) {
    const ParameterReport* p = estimate.find(b);
    if (p == nullptr) continue;  // a position sensor has no rotation block
    const Eigen::VectorXd& sd = block(check, b).standard_deviation;
    SCOPED_TRACE(calibrationBlockName(b));
    std::cout << calibrationBlockName(b) << ": check " << sd.transpose() << ", calibrator " << p->stddev.transpose()
              << "\n";
    ASSERT_EQ(p->stddev.size(), sd.size());
    ASSERT_TRUE(p->stddev.allFinite()) << p->stddev.transpose();
    for (Eigen::Index i = 0; i < sd.size(); ++i) {
      EXPECT_LT(sd(i), 1.25 * p->stddev(i)) << "axis " << i;
      EXPECT_GT(sd(i), 0.8 * p->stddev(i)) << "axis " << i;
    }
  }
}

TEST_P(CarDriveTest, GeneralMotionStaysObservableWithOdometryNoise) {
  Drive drive;
  drive.general = true;
  const WindowReport noisy = checkWindow(drive.window(), degeneracyOptions(GetParam(), true, Noise()));
  for (const CalibrationBlockReport& b : noisy.analysis.blocks) {
    EXPECT_EQ(b.verdict, Verdict::kObservable) << calibrationBlockName(b.block) << " sd " << b.standard_deviation.transpose();
  }
}

INSTANTIATE_TEST_SUITE_P(Sensors, CarDriveTest, ::testing::Bool(),
                         [](const ::testing::TestParamInfo<bool>& sensor) { return sensor.param ? "Gps" : "GlobalPose"; });

}  // namespace
}  // namespace obscal::test
