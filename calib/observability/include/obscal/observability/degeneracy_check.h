// The degeneracy check of one window: build the observability system of the configuration, analyse
// it, classify the motion, and explain each null direction (what the obscal_degeneracy tool and the
// calibrator's observability gate call).
//
// Contract
//   checkWindow(window, options) validates the options and the window (InvalidArgument naming the
//   problem) and returns a WindowReport:
//     A (kGlobalPose): buildGlobalPoseSystem at options.T_bc, tau_bc, pose_noise, odometry_noise;
//     B (kGlobalPosition): buildGlobalPositionSystem with the lever arm T_bc.translation() and
//       odometry_noise (zero, the default: exact odometry; the tool sets the calibrator's levels);
//     C (kImuCamera): vinsSceneFromPoses(window, options.scene) -- the IMU trajectory IS the given
//       poses and the landmarks are synthetic (vins_system.h states the assumptions) -- then
//       buildVinsSystem; the motion is classified on the camera frames.
//     D (kImuPose), E (kImuPosition), F (kImuOdometry): imuSensorWindowFromPoses(window) -- the IMU
//       trajectory IS the given poses (zero biases, inputs reproducing them) and the sensor measures
//       at every pose -- then buildImuPoseSystem (T_bc, pose_noise), buildImuPositionSystem (lever arm
//       T_bc.translation(), position_sigma_m), buildImuOdometrySystem (T_bc, increment_noise); the
//       motion is classified by classifyImuWindow (imu_null_directions.h). tau_bc is absorbed in the
//       measurement times (imu_sensor_systems.h).
//   directions holds the analytic null directions of the classes found (null_directions.h,
//   vins_null_directions.h), each marked in_nullspace or not; unexplained_nullity is the nullity
//   they do not account for (0 when the motion is one the analysis knows).
//   causesOf(block) lists the directions that move that calibration block: the reasons for its
//   verdict, with the advice that removes them.
// splitIntoWindows cuts samples into consecutive windows of window_s seconds (the last one may be
// shorter; a window of fewer than two samples is merged into the previous one); window_s <= 0 or
// infinite gives the whole input as one window.
#pragma once

#include <string>
#include <vector>

#include "obscal/core/se3.h"
#include "obscal/observability/motion_classes.h"
#include "obscal/observability/motion_sample.h"
#include "obscal/observability/null_directions.h"
#include "obscal/observability/observability_analysis.h"
#include "obscal/observability/pose_sensor_systems.h"
#include "obscal/observability/imu_sensor_systems.h"
#include "obscal/observability/vins_system.h"

namespace obscal {

enum class SensorConfiguration { kGlobalPose, kGlobalPosition, kImuCamera, kImuPose, kImuPosition, kImuOdometry };

// "A" .. "F" (case-insensitive on input); InvalidArgument otherwise.
SensorConfiguration parseSensorConfiguration(const std::string& name);
std::string sensorConfigurationName(SensorConfiguration configuration);
std::string sensorConfigurationDescription(SensorConfiguration configuration);
// True for A and B, whose body is local odometry taken as the process model (OdometryNoise applies).
bool odometryIsProcessModel(SensorConfiguration configuration);

struct DegeneracyOptions {
  SensorConfiguration configuration = SensorConfiguration::kGlobalPose;
  SE3 T_bc;
  double tau_bc_s = 0.0;
  GlobalPoseNoise pose_noise;
  double position_sigma_m = 0.01;
  OdometryNoise odometry_noise;  // A and B; zero: the odometry is exact
  PoseIncrementNoise increment_noise;  // F: per odometry increment
  VinsCamera camera;
  VinsSceneOptions scene;
  ParameterTolerances tolerances;
  MotionTolerances motion;
  RankCriterion rank;
};

struct WindowReport {
  Timestamp start_ns = 0;
  Timestamp end_ns = 0;
  std::size_t samples = 0;
  MotionClassification motion;
  ObservabilityAnalysis analysis;
  std::vector<ParameterBlock> columns;
  std::vector<NullDirection> directions;
  int unexplained_nullity = 0;

  std::vector<const NullDirection*> causesOf(CalibrationBlock block) const;
};

WindowReport checkWindow(const std::vector<MotionSample>& window, const DegeneracyOptions& options);

std::vector<std::vector<MotionSample>> splitIntoWindows(const std::vector<MotionSample>& samples, double window_s);

}  // namespace obscal
