#include "camera_imu_folder.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>

#include <opencv2/imgcodecs.hpp>

#include "obscal/io/kalibr_camchain.h"
#include "obscal/io/kalibr_target_config.h"
#include "obscal/simulation/imu_csv_writer.h"
#include "obscal/simulation/scenario.h"
#include "obscal/simulation/target_renderer.h"
#include "target_views.h"

namespace obscal::test {
namespace {

void writeImuYaml(const std::string& path, const simulation::ImuNoise& noise, double rate_hz) {
  std::ofstream out(path);
  out << std::setprecision(17) << "accelerometer_noise_density: " << noise.accelerometer_noise_density << "\n"
      << "accelerometer_random_walk: " << noise.accelerometer_random_walk << "\n"
      << "gyroscope_noise_density: " << noise.gyroscope_noise_density << "\n"
      << "gyroscope_random_walk: " << noise.gyroscope_random_walk << "\n"
      << "rostopic: /imu0\nupdate_rate: " << rate_hz << "\n";
}

}  // namespace

PinholeCamera halfResolutionEurocCamera() {
  // EuRoC cam0 (target_views.h) halved: f / 2, and (p + 0.5) / 2 - 0.5 for pixel centres at integers.
  return PinholeCamera(DistortionModel::kRadTan, {458.654 / 2, 457.296 / 2, (367.215 + 0.5) / 2 - 0.5, (248.375 + 0.5) / 2 - 0.5},
                       {-0.28340811, 0.07395907, 0.00019359, 1.76187114e-05});
}

CameraImuFolder writeCameraImuFolder(const std::string& directory, const CameraImuFolderOptions& o) {
  namespace fs = std::filesystem;
  const double imu_rate_hz = 200.0;
  simulation::Scenario s;
  s.motion_type = simulation::MotionType::kGeneral;
  s.motion.duration_s = o.duration_s;
  s.motion.seed = o.seed;
  s.motion.angle_amplitude_rad = 0.3;
  s.motion.angular_rate_rad_s = 0.01;
  s.motion.translation_amplitude_m = 0.2;
  s.extrinsic = {o.T_bc, o.tau_bc_s};
  s.global_pose.rate_hz = o.image_rate_hz;
  s.imu.rate_hz = imu_rate_hz;
  s.imu.noise = o.imu_noise;
  s.seed = o.seed;
  const simulation::SimulatedData data = simulation::simulate(s);

  CameraImuFolder out;
  out.folder = directory;
  out.T_bc = o.T_bc;
  out.tau_bc_s = o.tau_bc_s;
  fs::create_directories(fs::path(directory) / "cam0");
  simulation::writeEurocImu((fs::path(directory) / "imu0.csv").string(), data.imu);
  const CalibrationTarget target = testAprilGrid(6, 6);
  out.target_yaml = (fs::path(directory) / "target.yaml").string();
  io::writeKalibrTargetConfig(out.target_yaml, target);
  const PinholeCamera camera = halfResolutionEurocCamera();
  io::KalibrCamera entry("cam0", camera, kHalfEurocWidth, kHalfEurocHeight);
  entry.rostopic = "/cam0/image_raw";
  out.camchain_yaml = (fs::path(directory) / "camchain.yaml").string();
  io::writeKalibrCamchainImucam(out.camchain_yaml, {entry});
  out.imu_yaml = (fs::path(directory) / "imu.yaml").string();
  writeImuYaml(out.imu_yaml, o.imu_noise, imu_rate_hz);

  // The target faces the camera's mid-recording pose from target_distance_m (camera at z > 0 in t).
  const SE3 T_tc_mid(SO3::Exp(Eigen::Vector3d(M_PI, 0.0, 0.0)),
                     targetCentre(target) + Eigen::Vector3d(0.0, 0.0, o.target_distance_m));
  const SE3 T_ta = T_tc_mid * data.global_poses[data.global_poses.size() / 2].T_ac.inverse();
  simulation::TargetRenderOptions render;
  render.supersampling = o.supersampling;
  const simulation::TargetRenderer renderer(target, camera, kHalfEurocWidth, kHalfEurocHeight, render);
  for (const simulation::GlobalPoseSample& g : data.global_poses) {
    simulation::ImageDegradation degradation;
    degradation.noise_sigma_grey = o.noise_sigma_grey;
    degradation.noise_seed = o.seed * 100003u + out.images;
    const simulation::RenderedTarget rendered = renderer.render((T_ta * g.T_ac).inverse(), degradation);
    cv::imwrite((fs::path(directory) / "cam0" / (std::to_string(g.t_c_ns) + ".png")).string(), rendered.image);
    ++out.images;
    if (rendered.corner_ids.size() >= 16) ++out.images_with_corners;
  }
  return out;
}

}  // namespace obscal::test
