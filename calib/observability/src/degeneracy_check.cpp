#include "obscal/observability/degeneracy_check.h"

#include <cctype>
#include <cmath>

#include "obscal/core/errors.h"
#include "obscal/observability/imu_null_directions.h"
#include "obscal/observability/vins_null_directions.h"

namespace obscal {

SensorConfiguration parseSensorConfiguration(const std::string& name) {
  const std::string upper = name.size() == 1 ? std::string(1, static_cast<char>(std::toupper(name[0]))) : name;
  if (upper == "A") return SensorConfiguration::kGlobalPose;
  if (upper == "B") return SensorConfiguration::kGlobalPosition;
  if (upper == "C") return SensorConfiguration::kImuCamera;
  if (upper == "D") return SensorConfiguration::kImuPose;
  if (upper == "E") return SensorConfiguration::kImuPosition;
  if (upper == "F") return SensorConfiguration::kImuOdometry;
  throw InvalidArgument("unknown sensor configuration '" + name +
                        "': use A (odometry + global pose), B (odometry + global position), C (IMU + camera), "
                        "D (IMU + global pose), E (IMU + global position) or F (IMU + local odometry)");
}

std::string sensorConfigurationName(SensorConfiguration configuration) {
  switch (configuration) {
    case SensorConfiguration::kGlobalPose: return "A";
    case SensorConfiguration::kGlobalPosition: return "B";
    case SensorConfiguration::kImuCamera: return "C";
    case SensorConfiguration::kImuPose: return "D";
    case SensorConfiguration::kImuPosition: return "E";
    case SensorConfiguration::kImuOdometry: return "F";
  }
  throw InvalidArgument("sensorConfigurationName: unknown configuration");
}

std::string sensorConfigurationDescription(SensorConfiguration configuration) {
  switch (configuration) {
    case SensorConfiguration::kGlobalPose: return "local odometry + global pose sensor";
    case SensorConfiguration::kGlobalPosition: return "local odometry + global position sensor (GPS)";
    case SensorConfiguration::kImuCamera: return "IMU + monocular camera with landmarks";
    case SensorConfiguration::kImuPose: return "IMU + global pose sensor (world not gravity-aligned)";
    case SensorConfiguration::kImuPosition: return "IMU + global position sensor (GPS, gravity-aligned world)";
    case SensorConfiguration::kImuOdometry: return "IMU + local odometry (its own world)";
  }
  throw InvalidArgument("sensorConfigurationDescription: unknown configuration");
}

bool odometryIsProcessModel(SensorConfiguration configuration) {
  return configuration == SensorConfiguration::kGlobalPose || configuration == SensorConfiguration::kGlobalPosition;
}

std::vector<const NullDirection*> WindowReport::causesOf(CalibrationBlock block) const {
  std::vector<const NullDirection*> out;
  for (const ParameterBlock& column : columns) {
    if (column.calibration != block) continue;
    for (const NullDirection& d : directions) {
      if (touchesColumns(d, column.offset, column.size, analysis.column_scale)) out.push_back(&d);
    }
  }
  return out;
}

WindowReport checkWindow(const std::vector<MotionSample>& window, const DegeneracyOptions& options) {
  validateWindow(window);
  WindowReport report;
  report.start_ns = window.front().t_ns;
  report.end_ns = window.back().t_ns;
  report.samples = window.size();
  ObservabilitySystem system;
  switch (options.configuration) {
    case SensorConfiguration::kGlobalPose:
      system = buildGlobalPoseSystem(window, options.T_bc, options.tau_bc_s, options.pose_noise, options.odometry_noise);
      report.motion = classifyMotion(window, options.motion);
      report.directions = globalPoseNullDirections(window, report.motion);
      break;
    case SensorConfiguration::kGlobalPosition:
      system = buildGlobalPositionSystem(window, options.T_bc.translation(), options.tau_bc_s, options.position_sigma_m,
                                         options.odometry_noise);
      report.motion = classifyMotion(window, options.motion);
      report.directions = globalPositionNullDirections(window, report.motion, options.T_bc.translation());
      break;
    case SensorConfiguration::kImuCamera: {
      const VinsScene scene = vinsSceneFromPoses(window, options.scene);
      std::vector<std::size_t> used;
      system = buildVinsSystem(scene, options.T_bc, options.camera, &used);
      report.motion = classifyMotion(framesAsMotion(scene), options.motion);
      report.directions = vinsNullDirections(scene, used, options.T_bc, report.motion);
      break;
    }
    case SensorConfiguration::kImuPose:
    case SensorConfiguration::kImuPosition:
    case SensorConfiguration::kImuOdometry: {
      const ImuSensorWindow imu = imuSensorWindowFromPoses(window);
      report.motion = classifyImuWindow(imu, options.motion);
      if (options.configuration == SensorConfiguration::kImuPose) {
        system = buildImuPoseSystem(imu, options.T_bc, options.pose_noise);
        report.directions = imuPoseNullDirections(imu, report.motion, options.motion);
      } else if (options.configuration == SensorConfiguration::kImuPosition) {
        system = buildImuPositionSystem(imu, options.T_bc.translation(), options.position_sigma_m);
        report.directions = imuPositionNullDirections(imu, report.motion, options.T_bc.translation(), options.motion);
      } else {
        system = buildImuOdometrySystem(imu, options.T_bc, options.increment_noise);
        report.directions = imuOdometryNullDirections(imu, report.motion, options.motion);
      }
      break;
    }
  }
  report.analysis = analyseObservability(system, options.tolerances, options.rank);
  report.columns = system.blocks;
  report.unexplained_nullity = matchNullDirections(report.analysis, &report.directions);
  return report;
}

std::vector<std::vector<MotionSample>> splitIntoWindows(const std::vector<MotionSample>& samples, double window_s) {
  validateWindow(samples);
  if (!(window_s > 0.0) || !std::isfinite(window_s)) return {samples};
  std::vector<std::vector<MotionSample>> windows;
  const Timestamp length = fromSeconds(window_s);
  Timestamp start = samples.front().t_ns;
  for (const MotionSample& s : samples) {
    if (windows.empty() || s.t_ns >= start + length) {
      if (!windows.empty()) start += length * ((s.t_ns - start) / length);
      windows.emplace_back();
    }
    windows.back().push_back(s);
  }
  if (windows.size() > 1 && windows.back().size() < 2) {
    windows[windows.size() - 2].push_back(windows.back().front());
    windows.pop_back();
  }
  return windows;
}

}  // namespace obscal
