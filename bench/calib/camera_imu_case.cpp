#include "camera_imu_case.h"

#include <random>

namespace obscal::bench {

simulation::CameraImuOptions cameraImuOptions(double duration_s, std::uint32_t seed) {
  simulation::CameraImuOptions o;
  o.motion.duration_s = duration_s;
  o.seed = seed;
  return o;
}

std::vector<ProjectedImage> projectedImages(const simulation::CameraImuRecording& recording, double pixel_sigma_px,
                                            std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<ProjectedImage> images;
  std::vector<int> ids;
  std::vector<Eigen::Vector2d> pixels;
  for (std::size_t i = 0; i < recording.frameCount(); ++i) {
    recording.cornersInView(i, &ids, &pixels);
    if (static_cast<int>(ids.size()) < kMinCornersPerImage) continue;
    ProjectedImage image{i, recording.frameTimes()[i], {}};
    for (std::size_t k = 0; k < ids.size(); ++k) {
      const Eigen::Vector2d n(noise(rng), noise(rng));
      image.corners.push_back({ids[k], pixels[k] + pixel_sigma_px * n});
    }
    images.push_back(std::move(image));
  }
  return images;
}

CalibratorOptions calibratorOptions(const simulation::CameraImuOptions& sim, double pixel_sigma_px) {
  CalibratorOptions o;
  o.body_kind = BodySensorKind::kImu;
  o.pose_residuals = PoseResiduals::kTargetCorners;
  o.target_camera = std::make_shared<TargetCamera>(TargetCamera{sim.camera.camera, sim.target, pixel_sigma_px});
  const simulation::ImuNoise& n = sim.imu.noise;
  o.imu_noise = {n.gyroscope_noise_density, n.gyroscope_random_walk, n.accelerometer_noise_density,
                 n.accelerometer_random_walk};
  o.estimate_noise_from_data = false;
  return o;
}

CalibrationEstimate calibrate(const simulation::CameraImuRecording& recording,
                              const std::vector<ProjectedImage>& images, const CalibratorOptions& options) {
  Calibrator calibrator(options);
  std::size_t next = 0;
  for (const simulation::ImuSample& u : recording.imu()) {
    while (next < images.size() && images[next].t_c_ns <= u.t_ns) {
      calibrator.addTargetCorners(images[next].t_c_ns, images[next].corners);
      ++next;
    }
    calibrator.addImu(u.t_ns, {u.gyro_b, u.accel_b});
  }
  for (; next < images.size(); ++next) calibrator.addTargetCorners(images[next].t_c_ns, images[next].corners);
  return calibrator.estimate();
}

}  // namespace obscal::bench
