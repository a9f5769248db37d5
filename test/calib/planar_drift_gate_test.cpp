// The gate on planar motion against a global position sensor (a ground robot with wheel odometry
// and GPS), whatever the odometry drifts: the lever arm's height is structurally unobservable, so
// it is reported unobservable and held at the prior, and the in-plane lever arm and the time
// offset stay recovered.
#include <gtest/gtest.h>

#include "calibration_data.h"
#include "obscal/calib/calibrator.h"
#include "obscal/output/verdict_text.h"

namespace obscal {
namespace {

struct DriftCase {
  const char* name;
  double rotation_drift_rad_per_sqrt_s;
  double position_drift_m_per_sqrt_s;
  bool estimate_noise;
};

// Two minutes of a robot with GPS (2 cm) at 10 Hz and odometry drifting as `d` says.
test::CalibrationCase driveOf(simulation::MotionType motion, const DriftCase& d) {
  test::CalibrationCase c;
  c.motion = motion;
  c.position_sensor = true;
  c.duration_s = 120.0;
  c.global_rate_hz = 10.0;
  c.odometry_drifts = true;
  c.local_rotation_drift_rad_per_sqrt_s = d.rotation_drift_rad_per_sqrt_s;
  c.local_position_drift_m_per_sqrt_s = d.position_drift_m_per_sqrt_s;
  c.global_position_sigma_m = 0.02;
  return c;
}

CalibratorOptions optionsOf(const test::CalibrationCase& c, const DriftCase& d) {
  CalibratorOptions options = test::optionsFor(c);
  options.estimate_noise_from_data = d.estimate_noise;
  return options;
}

CalibrationEstimate calibrate(const test::CalibrationCase& c, const CalibratorOptions& options) {
  Calibrator calibrator(options);
  test::feed(calibrator, c, test::simulateCase(c));
  return calibrator.estimate();
}

class PlanarDriftGateTest : public ::testing::TestWithParam<DriftCase> {};

TEST_P(PlanarDriftGateTest, HoldsTheLeverArmHeightAtThePrior) {
  const test::CalibrationCase c = driveOf(simulation::MotionType::kPlanar, GetParam());
  const CalibratorOptions options = optionsOf(c, GetParam());
  const CalibrationEstimate e = calibrate(c, options);
  ASSERT_TRUE(e.valid) << e.status;
  ASSERT_EQ(e.parameters.size(), 2u);
  ASSERT_NE(e.find(CalibrationBlock::kExtrinsicTranslation), nullptr);
  const ParameterReport& lever = *e.find(CalibrationBlock::kExtrinsicTranslation);
  SCOPED_TRACE(verdictName(lever.verdict) + ": " + output::parameterReason(lever));
  EXPECT_EQ(lever.verdict, Verdict::kUnobservable);
  EXPECT_FALSE(lever.trusted);
  ASSERT_EQ(lever.unobservable_directions.size(), 1u);
  // The simulated plane is horizontal in the body frame's z: the held direction is the height.
  EXPECT_GT(std::abs(lever.unobservable_directions[0].z()), 0.99);
  const Eigen::Vector3d r = e.T_bc.translation();
  EXPECT_LT(std::abs(r.z() - options.prior_T_bc.translation().z()), 0.05 * lever.tolerance) << "height " << r.z();
  // The in-plane lever arm is still determined, within 4 of its reported standard deviations.
  for (int a = 0; a < 2; ++a) {
    EXPECT_LT(std::abs(r(a) - c.T_bc.translation()(a)), 4.0 * lever.stddev(a)) << "axis " << a;
  }
}

// The control: with the same drift, motion that tilts the body determines the height, so the
// widened motion tolerance does not hold what the data determine.
TEST_P(PlanarDriftGateTest, GeneralMotionStillDeterminesTheHeight) {
  const test::CalibrationCase c = driveOf(simulation::MotionType::kGeneral, GetParam());
  const CalibrationEstimate e = calibrate(c, optionsOf(c, GetParam()));
  ASSERT_TRUE(e.valid) << e.status;
  ASSERT_NE(e.find(CalibrationBlock::kExtrinsicTranslation), nullptr);
  const ParameterReport& lever = *e.find(CalibrationBlock::kExtrinsicTranslation);
  SCOPED_TRACE(verdictName(lever.verdict) + ": " + output::parameterReason(lever));
  EXPECT_NE(lever.verdict, Verdict::kUnobservable);
  EXPECT_LT(std::abs(e.T_bc.translation().z() - c.T_bc.translation().z()), 4.0 * lever.stddev.z());
}

INSTANTIATE_TEST_SUITE_P(
    WheelOdometry, PlanarDriftGateTest,
    ::testing::Values(DriftCase{"Mild", 1e-3, 3e-3, false}, DriftCase{"Strong", 5e-3, 0.03, false},
                      DriftCase{"StrongNoiseFromData", 5e-3, 0.03, true}),
    [](const ::testing::TestParamInfo<DriftCase>& param_info) { return std::string(param_info.param.name); });

}  // namespace
}  // namespace obscal
