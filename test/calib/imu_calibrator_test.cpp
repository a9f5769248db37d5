// The calibrator with an IMU as the body (issue 12) on simulated data with a known truth: the
// simulator's IMU (exact derivatives of the motion, white noise and bias random walks at Kalibr
// densities) against a global pose sensor and a GPS-like position sensor.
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
