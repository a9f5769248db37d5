// The calibrator with an IMU as the body (issue 12) on simulated data with a known truth: the
// simulator's IMU (exact derivatives of the motion, white noise and bias random walks at Kalibr
// densities) against a global pose sensor and a GPS-like position sensor.
#include <cmath>

#include <gtest/gtest.h>

#include "calibration_data.h"
#include "obscal/calib/calibrator.h"
#include "obscal/core/errors.h"
#include "obscal/output/verdict_text.h"

namespace obscal {
namespace {

using test::CalibrationCase;
constexpr CalibrationBlock kRot = CalibrationBlock::kExtrinsicRotation;
constexpr CalibrationBlock kTrans = CalibrationBlock::kExtrinsicTranslation;
constexpr CalibrationBlock kTime = CalibrationBlock::kTimeOffset;

CalibrationEstimate run(const CalibrationCase& c, const CalibratorOptions& options) {
  Calibrator calibrator(options);
  test::feed(calibrator, c, test::simulateCase(c));
  return calibrator.estimate();
}

// The error of each reported block against the truth, per axis.
Eigen::VectorXd blockError(const ParameterReport& p, const CalibrationEstimate& e, const CalibrationCase& c) {
  if (p.block == kRot) return (e.T_bc.rotation() * c.T_bc.rotation().inverse()).Log();
  if (p.block == kTrans) return e.T_bc.translation() - c.T_bc.translation();
  return Eigen::VectorXd::Constant(1, e.tau_bc_s - c.tau_bc_s);
}

void expectRecoveredAndTrusted(const CalibrationEstimate& e, const CalibrationCase& c, double sigmas) {
  ASSERT_TRUE(e.valid) << e.status;
  ASSERT_FALSE(e.parameters.empty());
  for (const ParameterReport& p : e.parameters) {
    const Eigen::VectorXd error = blockError(p, e, c);
    EXPECT_TRUE(p.trusted) << calibrationBlockName(p.block) << ": " << output::parameterReason(p);
    for (int a = 0; a < error.size(); ++a) {
      EXPECT_LT(std::abs(error(a)), sigmas * p.stddev(a)) << calibrationBlockName(p.block) << " axis " << a
                                                          << ": error " << error(a) << ", sigma " << p.stddev(a);
      EXPECT_LT(p.stddev(a), p.tolerance) << calibrationBlockName(p.block) << " axis " << a;
    }
  }
}

CalibrationCase imuCase() {
  CalibrationCase c;
  c.imu_body = true;
  return c;
}

TEST(ImuCalibratorTest, RecoversPoseSensorExtrinsicAndTimeOffsetUnderGeneralMotion) {
  // 40 s of general motion, 200 Hz IMU (EuRoC's ADIS16448 densities, biases of a few mrad/s and
  // cm/s^2), poses at 20 Hz with 2 mrad / 5 mm noise.
  const CalibrationCase c = imuCase();
  const CalibrationEstimate e = run(c, test::optionsFor(c));
  expectRecoveredAndTrusted(e, c, 4.0);
  EXPECT_GT(e.counts.marginalized, 0u) << "the window must have slid";
}

TEST(ImuCalibratorTest, RecoversPositionSensorLeverArm) {
  CalibrationCase c = imuCase();
  c.position_sensor = true;
  c.global_position_sigma_m = 0.01;
  const CalibrationEstimate e = run(c, test::optionsFor(c));
  expectRecoveredAndTrusted(e, c, 4.0);
}

// Degenerate motions (Table 2 of docs/observability.md): what the data cannot determine is
// reported untrusted, and what the gate holds stays at the prior.
TEST(ImuCalibratorTest, StaticRecordingHoldsEveryBlockAtThePrior) {
  CalibrationCase c = imuCase();
  c.motion = simulation::MotionType::kNoMotion;
  c.duration_s = 30.0;
  const CalibratorOptions options = test::optionsFor(c);
  const CalibrationEstimate e = run(c, options);
  ASSERT_TRUE(e.valid) << e.status;
  for (const ParameterReport& p : e.parameters) {
    EXPECT_FALSE(p.trusted) << calibrationBlockName(p.block);
    EXPECT_FALSE(std::isfinite(p.stddev.maxCoeff())) << calibrationBlockName(p.block) << ": not held";
  }
  EXPECT_LT((e.T_bc.rotation() * options.prior_T_bc.rotation().inverse()).Log().norm(), 1e-6);
  EXPECT_LT((e.T_bc.translation() - options.prior_T_bc.translation()).norm(), 1e-6);
  EXPECT_NEAR(e.tau_bc_s, options.prior_tau_bc_s, 1e-9);
}

TEST(ImuCalibratorTest, ConstantVelocityTrustsNeitherRotationNorTimeOffset) {
  // Constant IMU input: every calibration block is unobservable (Table 2, D93).
  CalibrationCase c = imuCase();
  c.motion = simulation::MotionType::kConstantVelocityWithoutRotation;
  c.duration_s = 30.0;
  const CalibrationEstimate e = run(c, test::optionsFor(c));
  ASSERT_TRUE(e.valid) << e.status;
  for (const ParameterReport& p : e.parameters) EXPECT_FALSE(p.trusted) << calibrationBlockName(p.block);
}

// Planar driving (Table 2, D92: rotation about one axis leaves the lever arm's component along it
// undetermined): the rotation trusted within 4 sigma, the height untrusted and held at the prior
// (to the pin's stiffness, calibration_pin.h, along the estimated axis).
void expectPlanarVerdict(CalibrationCase c) {
  c.motion = simulation::MotionType::kPlanar;
  c.duration_s = 30.0;
  const CalibratorOptions options = test::optionsFor(c);
  const CalibrationEstimate e = run(c, options);
  ASSERT_TRUE(e.valid) << e.status;
  const ParameterReport* rotation = e.find(kRot);
  const ParameterReport* translation = e.find(kTrans);
  ASSERT_TRUE(rotation && translation);
  EXPECT_TRUE(rotation->trusted) << output::parameterReason(*rotation);
  const Eigen::VectorXd error = blockError(*rotation, e, c);
  for (int a = 0; a < 3; ++a) EXPECT_LT(std::abs(error(a)), 4.0 * rotation->stddev(a)) << "axis " << a;
  EXPECT_FALSE(translation->trusted);
  EXPECT_FALSE(std::isfinite(translation->stddev(2))) << "not held: " << output::parameterReason(*translation);
  EXPECT_NEAR(e.T_bc.translation().z(), options.prior_T_bc.translation().z(), 0.05 * translation->tolerance);
}

TEST(ImuCalibratorTest, PlanarMotionTrustsRotationButNotTheLeverArmHeight) { expectPlanarVerdict(imuCase()); }

// IMU configuration F: the sensor is an odometry (20 Hz, drifting as a random walk) in a world of
// its own that is not gravity-aligned; only its increments enter.
CalibrationCase imuOdometryCase() {
  CalibrationCase c = imuCase();
  c.sensor_odometry = true;
  c.odometry_drifts = true;
  c.local_rate_hz = 20.0;
  c.T_oa = SE3(SO3::Exp(Eigen::Vector3d(0.06, -0.04, 1.1)), Eigen::Vector3d(3.0, -2.0, 0.5));
  return c;
}

TEST(ImuCalibratorTest, RecoversOdometrySensorExtrinsicAndTimeOffsetFromIncrements) {
  const CalibrationCase c = imuOdometryCase();
  const CalibrationEstimate e = run(c, test::optionsFor(c));
  ASSERT_TRUE(e.valid) << e.status;
  ASSERT_EQ(e.parameters.size(), 3u);
  for (const ParameterReport& p : e.parameters) {
    const Eigen::VectorXd error = blockError(p, e, c);
    for (int a = 0; a < error.size(); ++a) {
      EXPECT_LT(std::abs(error(a)), 4.0 * p.stddev(a)) << calibrationBlockName(p.block) << " axis " << a;
      EXPECT_LT(p.stddev(a), p.tolerance) << calibrationBlockName(p.block) << " axis " << a;
    }
  }
  // The time offset's halves disagree by about 4 sigma here (issue 12's closing note): only the
  // extrinsic is asserted trusted.
  EXPECT_TRUE(e.find(kRot)->trusted) << output::parameterReason(*e.find(kRot));
  EXPECT_TRUE(e.find(kTrans)->trusted) << output::parameterReason(*e.find(kTrans));
  EXPECT_GT(e.counts.marginalized, 0u) << "the window must have slid";
}

TEST(ImuCalibratorTest, PlanarOdometryHoldsTheLeverArmAlongTheRotationAxis) { expectPlanarVerdict(imuOdometryCase()); }

TEST(ImuCalibratorTest, RefusesTheOtherBodyStream) {
  const CalibrationCase c = imuCase();
  Calibrator calibrator(test::optionsFor(c));
  EXPECT_THROW(calibrator.addLocalPose(0, SE3()), InvalidArgument);
  Calibrator odometry(CalibratorOptions{});
  EXPECT_THROW(odometry.addImu(0, ImuSample{}), InvalidArgument);
}

TEST(ImuCalibratorTest, RejectsNonFiniteAndOutOfOrderSamples) {
  Calibrator calibrator(test::optionsFor(imuCase()));
  ImuSample bad;
  bad.gyro.x() = std::nan("");
  EXPECT_FALSE(calibrator.addImu(10, bad).accepted);
  EXPECT_TRUE(calibrator.addImu(10, ImuSample{}).accepted);
  const MeasurementStatus late = calibrator.addImu(10, ImuSample{});
  EXPECT_FALSE(late.accepted);
  EXPECT_NE(late.reason.find("not after"), std::string::npos) << late.reason;
  EXPECT_EQ(calibrator.counts().rejected_non_finite, 1u);
  EXPECT_EQ(calibrator.counts().rejected_out_of_order, 1u);
}

}  // namespace
}  // namespace obscal
