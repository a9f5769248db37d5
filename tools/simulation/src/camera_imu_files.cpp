#include "obscal/simulation/camera_imu_files.h"

#include <sstream>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "number_format.h"
#include "obscal/io/kalibr_camchain.h"
#include "obscal/io/kalibr_target_config.h"

namespace obscal {
namespace simulation {
namespace {

std::string number(double value) { return detail::formatDouble(value); }

void emitVector(YAML::Emitter& out, const char* key, const Eigen::VectorXd& v) {
  out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (Eigen::Index i = 0; i < v.size(); ++i) out << number(v[i]);
  out << YAML::EndSeq;
}

void emitMatrix(YAML::Emitter& out, const char* key, const Eigen::Matrix4d& M) {
  out << YAML::Key << key << YAML::Value << YAML::BeginSeq;
  for (int i = 0; i < 4; ++i) {
    out << YAML::Flow << YAML::BeginSeq << number(M(i, 0)) << number(M(i, 1)) << number(M(i, 2)) << number(M(i, 3))
        << YAML::EndSeq;
  }
  out << YAML::EndSeq;
}

void emitNumber(YAML::Emitter& out, const char* key, double value) {
  out << YAML::Key << key << YAML::Value << number(value);
}

std::string kalibrImuYaml(const ImuStreamOptions& imu, const std::string& rostopic) {
  std::ostringstream out;
  out << "#Accelerometers\n"
      << "accelerometer_noise_density: " << number(imu.noise.accelerometer_noise_density) << "\n"
      << "accelerometer_random_walk: " << number(imu.noise.accelerometer_random_walk) << "\n"
      << "#Gyroscopes\n"
      << "gyroscope_noise_density: " << number(imu.noise.gyroscope_noise_density) << "\n"
      << "gyroscope_random_walk: " << number(imu.noise.gyroscope_random_walk) << "\n"
      << "rostopic: " << rostopic << "\n"
      << "update_rate: " << number(imu.rate_hz) << "\n";
  return out.str();
}

std::string truthYaml(const CameraImuRecording& recording) {
  const CameraImuOptions& o = recording.options();
  const SE3& T_bc = o.extrinsic.T_bc;
  const Eigen::Quaterniond q = T_bc.rotation().quaternion();
  const TargetMotionOptions& m = o.motion;
  YAML::Emitter out;
  out << YAML::BeginMap;
  emitMatrix(out, "T_imu_cam", T_bc.matrix());
  emitMatrix(out, "T_cam_imu", T_bc.inverse().matrix());
  emitNumber(out, "timeshift_cam_imu", o.extrinsic.tau_bc_s);
  emitVector(out, "q_imu_cam_xyzw", Eigen::Vector4d(q.x(), q.y(), q.z(), q.w()));
  emitVector(out, "r_imu_cam", T_bc.translation());
  out << YAML::Key << "seed" << YAML::Value << o.seed;
  out << YAML::Key << "motion" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "type" << YAML::Value << (m.one_axis ? "target-wave-one-axis" : "target-wave");
  emitNumber(out, "duration_s", m.duration_s);
  out << YAML::Key << "start_time_ns" << YAML::Value << m.start_time_ns;
  emitVector(out, "target_centre", m.target_centre_t);
  emitNumber(out, "distance_m", m.distance_m);
  emitNumber(out, "distance_amplitude_m", m.distance_amplitude_m);
  emitNumber(out, "angle_amplitude_rad", m.angle_amplitude_rad);
  emitNumber(out, "wander_amplitude_m", m.wander_amplitude_m);
  emitNumber(out, "min_frequency_hz", m.min_frequency_hz);
  emitNumber(out, "max_frequency_hz", m.max_frequency_hz);
  out << YAML::EndMap;
  out << YAML::Key << "images" << YAML::Value << YAML::BeginMap;
  emitNumber(out, "rate_hz", o.image_rate_hz);
  out << YAML::Key << "width" << YAML::Value << o.camera.width;
  out << YAML::Key << "height" << YAML::Value << o.camera.height;
  emitNumber(out, "noise_sigma_grey", o.image_noise_sigma_grey);
  emitNumber(out, "exposure_s", o.exposure_s);
  out << YAML::Key << "blur_samples" << YAML::Value << o.blur_samples;
  out << YAML::Key << "supersampling" << YAML::Value << o.render.supersampling;
  out << YAML::Key << "frames" << YAML::Value << recording.frameCount();
  out << YAML::EndMap;
  out << YAML::Key << "imu" << YAML::Value << YAML::BeginMap;
  emitNumber(out, "rate_hz", o.imu.rate_hz);
  emitNumber(out, "gyroscope_noise_density", o.imu.noise.gyroscope_noise_density);
  emitNumber(out, "gyroscope_random_walk", o.imu.noise.gyroscope_random_walk);
  emitNumber(out, "accelerometer_noise_density", o.imu.noise.accelerometer_noise_density);
  emitNumber(out, "accelerometer_random_walk", o.imu.noise.accelerometer_random_walk);
  emitVector(out, "initial_gyro_bias", o.imu.noise.initial_gyro_bias_b);
  emitVector(out, "initial_accel_bias", o.imu.noise.initial_accel_bias_b);
  out << YAML::EndMap;
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace

CameraImuSideFiles cameraImuSideFiles(const CameraImuRecording& recording, const CameraImuTopics& topics) {
  const CameraImuOptions& o = recording.options();
  io::KalibrCamera cam0("cam0", o.camera.camera, o.camera.width, o.camera.height);
  cam0.rostopic = topics.image_topic;
  return {io::kalibrCamchainImucamText({cam0}), io::kalibrTargetConfigText(o.target),
          kalibrImuYaml(o.imu, topics.imu_topic), truthYaml(recording)};
}

}  // namespace simulation
}  // namespace obscal
