#include "options_validation.h"

#include <cmath>
#include <string>

#include "obscal/core/errors.h"

namespace obscal::detail {

void validateOptions(const CalibratorOptions& o) {
  auto positive = [](double v, const char* name) {
    if (!(v > 0.0) || !std::isfinite(v)) throw InvalidArgument(std::string("CalibratorOptions.") + name + " must be positive");
  };
  positive(o.local_rotation_noise_rad_per_sqrt_s, "local_rotation_noise_rad_per_sqrt_s");
  positive(o.local_translation_noise_m_per_sqrt_s, "local_translation_noise_m_per_sqrt_s");
  positive(o.global_rotation_noise_rad, "global_rotation_noise_rad");
  positive(o.global_translation_noise_m, "global_translation_noise_m");
  if (o.world_drift_centre_m &&
      (!o.world_drift_centre_m->position.allFinite() || !o.world_drift_centre_m->covariance.allFinite() ||
       !o.world_drift_centre_m->covariance.isApprox(o.world_drift_centre_m->covariance.transpose()) ||
       o.world_drift_centre_m->covariance.diagonal().minCoeff() < 0.0)) {
    throw InvalidArgument("CalibratorOptions.world_drift_centre_m must be finite with a symmetric covariance");
  }
  positive(o.robust_loss_scale, "robust_loss_scale");
  positive(o.tolerances.rotation_rad, "tolerances.rotation_rad");
  positive(o.tolerances.translation_m, "tolerances.translation_m");
  positive(o.tolerances.time_s, "tolerances.time_s");
  positive(o.initialisation_duration_s, "initialisation_duration_s");
  positive(o.max_local_gap_s, "max_local_gap_s");
  if (o.body_kind == BodySensorKind::kImu) {
    positive(o.imu_noise.gyroscope_noise_density, "imu_noise.gyroscope_noise_density");
    positive(o.imu_noise.gyroscope_random_walk, "imu_noise.gyroscope_random_walk");
    positive(o.imu_noise.accelerometer_noise_density, "imu_noise.accelerometer_noise_density");
    positive(o.imu_noise.accelerometer_random_walk, "imu_noise.accelerometer_random_walk");
  }
  if (o.pose_residuals == PoseResiduals::kIncrements &&
      (o.body_kind != BodySensorKind::kImu || o.global_kind != GlobalSensorKind::kPose)) {
    throw InvalidArgument(
        "CalibratorOptions.pose_residuals = kIncrements needs body_kind kImu and global_kind kPose (an IMU against an "
        "odometry)");
  }
  if (o.pose_residuals == PoseResiduals::kTargetCorners) {
    if (o.body_kind != BodySensorKind::kImu || o.global_kind != GlobalSensorKind::kPose) {
      throw InvalidArgument(
          "CalibratorOptions.pose_residuals = kTargetCorners needs body_kind kImu and global_kind kPose (an IMU against "
          "a camera seeing a target)");
    }
    if (!o.target_camera) throw InvalidArgument("CalibratorOptions.target_camera must be set for kTargetCorners");
    positive(o.target_camera->pixel_sigma_px, "target_camera.pixel_sigma_px");
  } else if (o.target_camera) {
    throw InvalidArgument("CalibratorOptions.target_camera is set but pose_residuals is not kTargetCorners");
  }
  if (!(o.min_keyframe_spacing_s >= 0.0) || !std::isfinite(o.min_keyframe_spacing_s)) {
    throw InvalidArgument("CalibratorOptions.min_keyframe_spacing_s must be zero (automatic) or positive");
  }
  if (!(o.time_offset_search_min_s < o.time_offset_search_max_s) || !std::isfinite(o.time_offset_search_min_s) ||
      !std::isfinite(o.time_offset_search_max_s)) {
    throw InvalidArgument("CalibratorOptions: time_offset_search_min_s must be below time_offset_search_max_s, both finite");
  }
  if (!(o.prior_tau_bc_s >= o.time_offset_search_min_s && o.prior_tau_bc_s <= o.time_offset_search_max_s)) {
    throw InvalidArgument("CalibratorOptions.prior_tau_bc_s (" + std::to_string(o.prior_tau_bc_s) +
                          " s) must lie in the time-offset search range [" + std::to_string(o.time_offset_search_min_s) +
                          ", " + std::to_string(o.time_offset_search_max_s) + "] s");
  }
  if (o.window_keyframes < 4) throw InvalidArgument("CalibratorOptions.window_keyframes must be at least 4");
  if (o.max_iterations < 1) throw InvalidArgument("CalibratorOptions.max_iterations must be at least 1");
}


}  // namespace obscal::detail
