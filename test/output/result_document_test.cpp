// What the result document says the sensor's poses were used as (tools/output/result_document.h):
// the options the tool built the calibrator with decide it, since the estimate does not carry it.
#include "obscal/output/result_document.h"

#include <gtest/gtest.h>

namespace obscal {
namespace {

CalibrationEstimate poseEstimate() {
  CalibrationEstimate e;
  e.valid = true;
  e.status = "initialised";
  e.T_bc = SE3(SO3::Exp(Eigen::Vector3d(0.1, -0.2, 0.3)), Eigen::Vector3d(0.1, 0.2, -0.3));
  e.tau_bc_s = 0.01;
  e.covariance = Eigen::MatrixXd::Identity(7, 7) * 1e-6;
  return e;
}

CalibratorOptions imuOptions(PoseResiduals residuals) {
  CalibratorOptions o;
  o.body_kind = BodySensorKind::kImu;
  o.pose_residuals = residuals;
  return o;
}

TEST(ResultDocumentTest, OdometrySensorSaysItsIncrementsWereUsedAndNoWorldIsReported) {
  const output::Document doc = output::calibrationDocument(poseEstimate(), imuOptions(PoseResiduals::kIncrements));
  EXPECT_EQ(doc["sensor"], "local_odometry");
  EXPECT_EQ(doc["sensor_poses"].get<std::string>().rfind("increments:", 0), 0u);
  EXPECT_NE(doc["sensor_poses"].get<std::string>().find("configuration F"), std::string::npos);
  EXPECT_NE(doc["world"].get<std::string>().find("cancels from the increments"), std::string::npos);
  EXPECT_NE(doc["noise_levels"]["note"].get<std::string>().find("odometry's increments"), std::string::npos);
  // The schema's order: the sensor's account right after `sensor`, before the estimate.
  std::vector<std::string> keys;
  for (auto it = doc.begin(); it != doc.end(); ++it) keys.push_back(it.key());
  ASSERT_GE(keys.size(), 8u);
  EXPECT_EQ(keys[4], "sensor");
  EXPECT_EQ(keys[5], "sensor_poses");
  EXPECT_EQ(keys[6], "world");
  EXPECT_EQ(keys[7], "T_body_sensor");
}

// Only the increments change the document: an IMU or odometry body against absolute poses writes
// the same bytes, and says nothing of increments or worlds.
TEST(ResultDocumentTest, AbsolutePosesKeepTheGlobalSensorDocument) {
  const CalibrationEstimate e = poseEstimate();
  const std::string odometry_body = output::renderYaml(output::calibrationDocument(e, CalibratorOptions()));
  const std::string imu_body = output::renderYaml(output::calibrationDocument(e, imuOptions(PoseResiduals::kAbsolute)));
  EXPECT_EQ(odometry_body, imu_body);
  const output::Document doc = output::calibrationDocument(e, CalibratorOptions());
  EXPECT_EQ(doc["sensor"], "global_pose");
  EXPECT_FALSE(doc.contains("sensor_poses"));
  EXPECT_FALSE(doc.contains("world"));
  EXPECT_FALSE(doc["noise_levels"].contains("note"));
  EXPECT_FALSE(doc.contains("odometry_translation_frame"));

  CalibrationEstimate position = e;
  position.sensor = GlobalSensorKind::kPosition;
  position.covariance = Eigen::MatrixXd::Identity(4, 4) * 1e-6;
  EXPECT_EQ(output::calibrationDocument(position, CalibratorOptions())["sensor"], "global_position");
}

// A walk about a fixed point of the global world is reported with the point; about the body, the
// default, nothing is added (D117).
TEST(ResultDocumentTest, AWalkAboutAFixedPointIsReportedWithThePoint) {
  CalibrationEstimate e = poseEstimate();
  EXPECT_FALSE(output::calibrationDocument(e, CalibratorOptions())["noise_levels"].contains("local_walk_about"));
  e.noise.world_drift_centre_a = DriftCentre{Eigen::Vector3d(0.5, -1.0, 2.0), Eigen::Matrix3d::Identity() * 0.04};
  const output::Document doc = output::calibrationDocument(e, CalibratorOptions());
  EXPECT_NE(doc["noise_levels"]["local_walk_about"].get<std::string>().find("fixed point"), std::string::npos);
  const auto& point = doc["noise_levels"]["local_walk_point_from_first_global_position_m"];
  ASSERT_EQ(point.size(), 3u);
  EXPECT_EQ(point[1].get<double>(), -1.0);
  EXPECT_NEAR(doc["noise_levels"]["local_walk_point_stddev_m"][2].get<double>(), 0.2, 1e-15);
}

// An estimated odometry translation frame is reported in degrees, in the body frame (D45).
TEST(ResultDocumentTest, AnEstimatedTranslationFrameIsReportedInDegrees) {
  CalibrationEstimate e = poseEstimate();
  e.odometry_translation_frame = Eigen::Vector3d(M_PI / 180.0, 0.0, -M_PI / 90.0);
  const output::Document doc = output::calibrationDocument(e, CalibratorOptions());
  ASSERT_TRUE(doc.contains("odometry_translation_frame"));
  const auto& deg = doc["odometry_translation_frame"]["rotation_vector_deg"];
  ASSERT_EQ(deg.size(), 3u);
  EXPECT_NEAR(deg[0].get<double>(), 1.0, 1e-12);
  EXPECT_NEAR(deg[1].get<double>(), 0.0, 1e-12);
  EXPECT_NEAR(deg[2].get<double>(), -2.0, 1e-12);
}

}  // namespace
}  // namespace obscal
