// The calibration does not depend on where the global sensor's world has its origin: positions in
// UTM coordinates (x about 4.6e5 m, y about 5.4e6 m, as ../shared/data/evo/georeferenced.tum has
// them) give the estimate and the covariance of the same data near the origin. Large coordinates
// once made the window's relative Schur ridge (kSchurRidge times the largest diagonal, which grows
// with |r|^2) act as a false attitude prior.
#include <gtest/gtest.h>

#include "calibration_data.h"
#include "obscal/calib/calibrator.h"

namespace obscal {
namespace {

const Eigen::Vector3d kUtmOrigin(461300.0, 5376900.0, 310.0);

MeasurementLog shiftedWorld(MeasurementLog log, const Eigen::Vector3d& shift) {
  for (GlobalMeasurement& m : log.global) {
    m.T_ac = SE3(m.T_ac.rotation(), m.T_ac.translation() + shift);
    m.r_ca_a += shift;
  }
  return log;
}

CalibrationEstimate calibrate(const MeasurementLog& log, const CalibratorOptions& options) {
  Calibrator calibrator(options);
  replay(log, calibrator);
  return calibrator.estimate();
}

void expectSameCalibration(const test::CalibrationCase& c) {
  CalibratorOptions options = test::optionsFor(c);
  options.consistency_check = false;
  const MeasurementLog log = test::measurementLog(c, test::simulateCase(c));
  const CalibrationEstimate near = calibrate(log, options);
  const CalibrationEstimate far = calibrate(shiftedWorld(log, kUtmOrigin), options);
  ASSERT_TRUE(near.valid) << near.status;
  ASSERT_TRUE(far.valid) << far.status;
  ASSERT_EQ(near.covariance.rows(), far.covariance.rows());
  const Eigen::VectorXd sd_near = near.covariance.diagonal().cwiseSqrt();
  const Eigen::VectorXd sd_far = far.covariance.diagonal().cwiseSqrt();
  for (int i = 0; i < sd_near.size(); ++i) {
    EXPECT_NEAR(sd_far(i) / sd_near(i), 1.0, 0.01) << "standard deviation " << i << ": near " << sd_near(i)
                                                   << ", far " << sd_far(i);
  }
  const Eigen::Vector3d d_rotation = (near.T_bc.rotation().inverse() * far.T_bc.rotation()).Log();
  const Eigen::Vector3d d_translation = far.T_bc.translation() - near.T_bc.translation();
  EXPECT_LT(d_rotation.norm(), 1e-6) << d_rotation.transpose();
  EXPECT_LT(d_translation.norm(), 1e-5) << d_translation.transpose();
  EXPECT_NEAR(far.tau_bc_s, near.tau_bc_s, 1e-6);
}

TEST(WorldOriginTest, GlobalPosesFarFromTheOriginGiveTheSameCalibration) {
  test::CalibrationCase c;
  c.duration_s = 30.0;
  expectSameCalibration(c);
}

TEST(WorldOriginTest, GlobalPositionsFarFromTheOriginGiveTheSameCalibration) {
  test::CalibrationCase c;
  c.duration_s = 30.0;
  c.position_sensor = true;
  expectSameCalibration(c);
}

TEST(WorldOriginTest, AnImuAgainstGlobalPositionsFarFromTheOriginGivesTheSameCalibration) {
  test::CalibrationCase c;
  c.duration_s = 30.0;
  c.imu_body = true;
  c.position_sensor = true;
  expectSameCalibration(c);
}

}  // namespace
}  // namespace obscal
