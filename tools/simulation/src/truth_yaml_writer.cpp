#include "obscal/simulation/truth_yaml_writer.h"

#include <yaml-cpp/yaml.h>

#include "number_format.h"
#include "obscal/core/errors.h"
#include "obscal/io/atomic_file.h"

namespace obscal {
namespace simulation {
namespace {

// Doubles go through formatDouble: shortest round-trip text, the same with every yaml-cpp version.
std::string number(double value) { return detail::formatDouble(value); }

void emitVector(YAML::Emitter& out, const char* key, const Eigen::Vector3d& v) {
  out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq << number(v.x()) << number(v.y()) << number(v.z()) << YAML::EndSeq;
}

void emitPoseNoise(YAML::Emitter& out, const char* key, const PoseNoise& noise) {
  out << YAML::Key << key << YAML::Value << YAML::BeginMap;
  emitVector(out, "rotation_rad", noise.rotation_rad);
  emitVector(out, "position_m", noise.position_m);
  out << YAML::EndMap;
}

}  // namespace

std::string truthYaml(const Scenario& scenario, const Motion& motion) {
  const SE3& T_bc = scenario.extrinsic.T_bc;
  const Eigen::Quaterniond q_bc = T_bc.rotation().quaternion();
  const Eigen::Matrix4d M = T_bc.matrix();
  const ImuNoise& imu = scenario.imu.noise;
  const MotionOptions& options = motion.options();

  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "motion_type" << YAML::Value << motionTypeName(motion.type());
  out << YAML::Key << "motion_description" << YAML::Value << motionTypeDescription(motion.type());
  out << YAML::Key << "constraints" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (const Constraint c : motion.constraints()) out << constraintName(c);
  out << YAML::EndSeq;
  out << YAML::Key << "duration_s" << YAML::Value << number(options.duration_s);
  out << YAML::Key << "start_time_ns" << YAML::Value << options.start_time_ns;
  out << YAML::Key << "seed" << YAML::Value << scenario.seed;

  out << YAML::Key << "T_body_sensor" << YAML::Value << YAML::BeginSeq;
  for (int i = 0; i < 4; ++i) {
    out << YAML::Flow << YAML::BeginSeq << number(M(i, 0)) << number(M(i, 1)) << number(M(i, 2)) << number(M(i, 3)) << YAML::EndSeq;
  }
  out << YAML::EndSeq;
  out << YAML::Key << "extrinsic" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "q_body_sensor_xyzw" << YAML::Value << YAML::Flow << YAML::BeginSeq << number(q_bc.x())
      << number(q_bc.y()) << number(q_bc.z()) << number(q_bc.w()) << YAML::EndSeq;
  emitVector(out, "r_body_sensor", T_bc.translation());
  out << YAML::EndMap;
  out << YAML::Key << "timeshift_sensor_body" << YAML::Value << number(scenario.extrinsic.tau_bc_s);

  out << YAML::Key << "rates_hz" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "local_pose" << YAML::Value << number(scenario.local_pose.rate_hz);
  out << YAML::Key << "global_pose" << YAML::Value << number(scenario.global_pose.rate_hz);
  out << YAML::Key << "global_position" << YAML::Value << number(scenario.global_position.rate_hz);
  out << YAML::Key << "imu" << YAML::Value << number(scenario.imu.rate_hz);
  out << YAML::EndMap;

  out << YAML::Key << "noise" << YAML::Value << YAML::BeginMap;
  emitPoseNoise(out, "local_pose", scenario.local_pose.noise);
  emitPoseNoise(out, "global_pose", scenario.global_pose.noise);
  out << YAML::Key << "global_position" << YAML::Value << YAML::BeginMap;
  emitVector(out, "position_m", scenario.global_position.noise_m);
  out << YAML::EndMap;
  out << YAML::Key << "imu" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "gyroscope_noise_density" << YAML::Value << number(imu.gyroscope_noise_density);
  out << YAML::Key << "gyroscope_random_walk" << YAML::Value << number(imu.gyroscope_random_walk);
  out << YAML::Key << "accelerometer_noise_density" << YAML::Value << number(imu.accelerometer_noise_density);
  out << YAML::Key << "accelerometer_random_walk" << YAML::Value << number(imu.accelerometer_random_walk);
  emitVector(out, "initial_gyro_bias", imu.initial_gyro_bias_b);
  emitVector(out, "initial_accel_bias", imu.initial_accel_bias_b);
  out << YAML::EndMap;
  out << YAML::EndMap;

  out << YAML::Key << "geodetic_origin" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "latitude_deg" << YAML::Value << number(scenario.origin.latitude_deg);
  out << YAML::Key << "longitude_deg" << YAML::Value << number(scenario.origin.longitude_deg);
  out << YAML::Key << "altitude_m" << YAML::Value << number(scenario.origin.altitude_m);
  out << YAML::EndMap;

  out << YAML::Key << "motion_options" << YAML::Value << YAML::BeginMap;
  emitVector(out, "rotation_axis", motion.rotationAxis());
  emitVector(out, "translation_axis", motion.translationAxis());
  out << YAML::Key << "angle_amplitude_rad" << YAML::Value << number(options.angle_amplitude_rad);
  out << YAML::Key << "angular_rate_rad_s" << YAML::Value << number(options.angular_rate_rad_s);
  out << YAML::Key << "translation_amplitude_m" << YAML::Value << number(options.translation_amplitude_m);
  out << YAML::Key << "speed_m_s" << YAML::Value << number(options.speed_m_s);
  out << YAML::Key << "acceleration_m_s2" << YAML::Value << number(options.acceleration_m_s2);
  out << YAML::EndMap;
  out << YAML::EndMap;
  if (!out.good()) throw Error("ground-truth YAML emitter failed: " + out.GetLastError());
  return std::string(out.c_str()) + "\n";
}

void writeTruthYaml(const std::string& path, const Scenario& scenario, const Motion& motion) {
  io::writeTextFileAtomically(path, truthYaml(scenario, motion));
}

}  // namespace simulation
}  // namespace obscal
