// The calibrator with an IMU body on data recorded by others (../shared/data, SOURCES.md there):
// EuRoC MH_01's IMU against the ground truth of the same IMU (body = IMU, same clock), and a Jackal's
// IMU against its wheel odometry (robot_localization's test2.bag, configuration F).
#include <cmath>

#include <gtest/gtest.h>

#include "obscal/calib/calibrator.h"
#include "obscal/calib/measurement_log.h"
#include "obscal/io/imu_files.h"
#include "obscal/io/pose_files.h"
#include "obscal/io/stream_input.h"
#include "obscal/output/verdict_text.h"
#include "shared_data.h"

namespace obscal {
namespace {

const std::string kMh01 = test::sharedDataDir() + "/euroc_mh01/";
const std::string kJackalBag = test::sharedDataDir() + "/robot_localization/test2.bag";

// Known (SOURCES.md): the ground truth is the pose of the IMU itself on the IMU's clock, so the
// extrinsic is the identity and the time offset near 0. Issue 12's bar: within 0.2 deg, 1 cm, 1 ms.
TEST(ImuRealDataTest, EurocMh01ImuAgainstGroundTruthIsIdentity) {
  OBSCAL_REQUIRE_SHARED_FILE(kMh01 + "imu0_data.csv");
  OBSCAL_REQUIRE_SHARED_FILE(kMh01 + "ground_truth_imu.tum");
  io::ReadOptions read;
  read.skip_invalid_lines = true;  // the file ends in 7 junk lines (SOURCES.md)
  const std::vector<io::ImuReading> imu = io::readImuFile(kMh01 + "imu0_data.csv", read);
  const std::vector<StampedPose> truth = io::readPoseFile(kMh01 + "ground_truth_imu.tum");
  ASSERT_GT(imu.size(), 30000u);

  CalibratorOptions options;
  options.body_kind = BodySensorKind::kImu;
  MeasurementLog log;
  log.body = BodySensorKind::kImu;
  for (const io::ImuReading& r : imu) log.imu.push_back({r.t_ns, {r.gyro, r.accel}});
  for (const StampedPose& p : truth) log.global.push_back({p.t_ns, p.T_ab, Eigen::Vector3d::Zero(), {}});
  Calibrator calibrator(options);
  replay(log, calibrator);
  const CalibrationEstimate e = calibrator.estimate();
  ASSERT_TRUE(e.valid) << e.status;
  const Eigen::Vector3d dphi = e.T_bc.rotation().Log();
  RecordProperty("rotation_deg", std::to_string(dphi.norm() * 180.0 / M_PI));
  RecordProperty("translation_m", std::to_string(e.T_bc.translation().norm()));
  RecordProperty("tau_ms", std::to_string(e.tau_bc_s * 1e3));
  EXPECT_LT(dphi.norm() * 180.0 / M_PI, 0.2) << dphi.transpose();
  EXPECT_LT(e.T_bc.translation().norm(), 0.01) << e.T_bc.translation().transpose();
  EXPECT_LT(std::abs(e.tau_bc_s), 0.001);
  for (const ParameterReport& p : e.parameters) {
    EXPECT_TRUE(p.trusted) << calibrationBlockName(p.block) << ": " << output::parameterReason(p);
  }
}

// The Jackal's wheel odometry turns 35.7 rad over the minute where its gyro (and the IMU's own
// orientation) turns 4.8 rad: a skid-steer robot's wheels slip in every turn. No extrinsic explains
// both streams, so the estimate of the extrinsic rotation must not be trusted, whatever it is.
TEST(ImuRealDataTest, JackalWheelOdometryThatContradictsTheGyroIsNotTrusted) {
  OBSCAL_REQUIRE_SHARED_FILE(kJackalBag);
  const io::LoadedImuStream imu = io::loadImuStream(io::imuBagTopicRequest(kJackalBag, "/imu/data"));
  const io::LoadedStream odometry =
      io::loadStream(io::bagTopicRequest("local", kJackalBag, "/jackal_velocity_controller/odom", "", ""));
  double gyro_yaw = 0.0, odometry_yaw = 0.0;
  for (std::size_t k = 1; k < imu.readings.size(); ++k) {
    gyro_yaw += imu.readings[k].gyro.z() * toSeconds(imu.readings[k].t_ns - imu.readings[k - 1].t_ns);
  }
  for (std::size_t k = 1; k < odometry.poses.size(); ++k) {
    odometry_yaw += (odometry.poses[k - 1].T_ab.rotation().inverse() * odometry.poses[k].T_ab.rotation()).Log().z();
  }
  ASSERT_GT(std::abs(odometry_yaw), 5.0 * std::abs(gyro_yaw)) << "the premise: odometry " << odometry_yaw
                                                               << " rad, gyro " << gyro_yaw << " rad";

  CalibratorOptions options;
  options.body_kind = BodySensorKind::kImu;
  options.pose_residuals = PoseResiduals::kIncrements;
  MeasurementLog log;
  log.body = BodySensorKind::kImu;
  for (const io::ImuReading& r : imu.readings) log.imu.push_back({r.t_ns, {r.gyro, r.accel}});
  for (const StampedPose& p : odometry.poses) log.global.push_back({p.t_ns, p.T_ab, Eigen::Vector3d::Zero(), {}});
  Calibrator calibrator(options);
  replay(log, calibrator);
  const CalibrationEstimate e = calibrator.estimate();
  ASSERT_TRUE(e.valid) << e.status;
  const ParameterReport* rotation = e.find(CalibrationBlock::kExtrinsicRotation);
  ASSERT_NE(rotation, nullptr);
  EXPECT_FALSE(rotation->trusted) << "rotation vector " << e.T_bc.rotation().Log().transpose() << " rad";
  EXPECT_FALSE(e.allTrusted());
}

}  // namespace
}  // namespace obscal
