#include "obscal/lcm/message_conversion.h"

#include <algorithm>
#include <string>

#include <Eigen/Geometry>

#include "obscal/core/errors.h"
#include "obscal/observability/observability_analysis.h"
#include "obscal/output/verdict_text.h"

namespace obscal::lcm_bridge {
namespace {

// The tolerance obscal_calibrate accepts for quaternions read from files (calibrate_config.cpp):
// messages are often written with single-precision or rounded quaternions.
constexpr double kQuaternionTolerance = 1e-3;

SO3 rotationOf(const double xyzw[4]) {
  const Eigen::Quaterniond q(xyzw[3], xyzw[0], xyzw[1], xyzw[2]);
  if (!q.coeffs().allFinite()) throw InvalidArgument("quaternion is not finite");
  return SO3::fromQuaternion(q, kQuaternionTolerance);
}

obscal_lcm::parameter_status_t absentBlock(const std::string& name) {
  obscal_lcm::parameter_status_t p;
  p.name = name;
  p.present = false;
  p.trusted = false;
  p.dimension = 0;
  p.tolerance = 0.0;
  return p;
}

obscal_lcm::parameter_status_t blockMessage(const ParameterReport& report) {
  obscal_lcm::parameter_status_t p;
  p.name = calibrationBlockName(report.block);
  p.present = true;
  p.trusted = report.trusted;
  p.verdict = verdictName(report.verdict);
  p.dimension = static_cast<int8_t>(report.stddev.size());
  p.stddev.assign(report.stddev.data(), report.stddev.data() + report.stddev.size());
  p.tolerance = report.tolerance;
  p.reason = output::parameterReason(report);
  p.advice = output::parameterAdvice(report);
  return p;
}

}  // namespace

PoseInput toPose(const obscal_lcm::pose_with_covariance_t& m) {
  PoseInput in;
  in.t_ns = m.t_ns;
  in.T = SE3(rotationOf(m.orientation_xyzw), Eigen::Vector3d(m.position[0], m.position[1], m.position[2]));
  if (m.has_covariance) in.covariance = Eigen::Map<const Eigen::Matrix<double, 6, 6, Eigen::RowMajor>>(m.covariance);
  return in;
}

PositionInput toPosition(const obscal_lcm::position_with_covariance_t& m) {
  PositionInput in;
  in.t_ns = m.t_ns;
  in.r = Eigen::Vector3d(m.position[0], m.position[1], m.position[2]);
  if (m.has_covariance) in.covariance = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(m.covariance);
  return in;
}

ImuInput toImu(const obscal_lcm::imu_with_covariance_t& m) {
  ImuInput in;
  in.t_ns = m.t_ns;
  in.gyro = Eigen::Map<const Eigen::Vector3d>(m.angular_velocity);
  in.accel = Eigen::Map<const Eigen::Vector3d>(m.linear_acceleration);
  if (m.has_covariance) {
    in.gyro_covariance = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(m.angular_velocity_covariance);
    in.accel_covariance = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(m.linear_acceleration_covariance);
  }
  return in;
}

obscal_lcm::pose_with_covariance_t toMessage(Timestamp t_ns, const SE3& T, const Matrix6d* covariance) {
  obscal_lcm::pose_with_covariance_t m{};
  m.t_ns = t_ns;
  Eigen::Map<Eigen::Vector3d>(m.position) = T.translation();
  Eigen::Map<Eigen::Vector4d>(m.orientation_xyzw) = T.rotation().quaternion().coeffs();
  m.has_covariance = covariance != nullptr;
  if (covariance) Eigen::Map<Eigen::Matrix<double, 6, 6, Eigen::RowMajor>>(m.covariance) = *covariance;
  return m;
}

obscal_lcm::position_with_covariance_t toMessage(Timestamp t_ns, const Eigen::Vector3d& r,
                                                 const Eigen::Matrix3d* covariance) {
  obscal_lcm::position_with_covariance_t m{};
  m.t_ns = t_ns;
  Eigen::Map<Eigen::Vector3d>(m.position) = r;
  m.has_covariance = covariance != nullptr;
  if (covariance) Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(m.covariance) = *covariance;
  return m;
}

obscal_lcm::imu_with_covariance_t toMessage(const ImuInput& reading) {
  if (reading.gyro_covariance.has_value() != reading.accel_covariance.has_value()) {
    throw InvalidArgument("an IMU message carries both covariances or neither");
  }
  obscal_lcm::imu_with_covariance_t m{};
  m.t_ns = reading.t_ns;
  Eigen::Map<Eigen::Vector3d>(m.angular_velocity) = reading.gyro;
  Eigen::Map<Eigen::Vector3d>(m.linear_acceleration) = reading.accel;
  m.has_covariance = reading.gyro_covariance.has_value();
  if (m.has_covariance) {
    Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(m.angular_velocity_covariance) = *reading.gyro_covariance;
    Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(m.linear_acceleration_covariance) = *reading.accel_covariance;
  }
  return m;
}

obscal_lcm::calibration_status_t toStatusMessage(const CalibrationEstimate& e) {
  obscal_lcm::calibration_status_t s{};
  s.valid = e.valid;
  s.status = e.status;
  s.position_sensor = e.sensor == GlobalSensorKind::kPosition;
  Eigen::Map<Eigen::Vector3d>(s.translation) = e.T_bc.translation();
  Eigen::Map<Eigen::Vector4d>(s.orientation_xyzw) = e.T_bc.rotation().quaternion().coeffs();
  s.time_offset_s = e.tau_bc_s;
  s.all_trusted = e.allTrusted();
  const auto block = [&](CalibrationBlock b) {
    const ParameterReport* report = e.valid ? e.find(b) : nullptr;
    return report ? blockMessage(*report) : absentBlock(calibrationBlockName(b));
  };
  s.extrinsic_rotation = block(CalibrationBlock::kExtrinsicRotation);
  s.extrinsic_translation = block(CalibrationBlock::kExtrinsicTranslation);
  s.time_offset = block(CalibrationBlock::kTimeOffset);
  return s;
}

}  // namespace obscal::lcm_bridge
