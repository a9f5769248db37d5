// Options of the sliding-window calibrator, with the defaults a user gets without configuring.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>

#include "obscal/calib/noise_levels.h"  // DriftCentre
#include "obscal/core/se3.h"
#include "obscal/models/calibration_target.h"
#include "obscal/models/pinhole_camera.h"
#include "obscal/observability/parameters.h"  // ParameterTolerances: 0.5 deg, 2 cm, 2 ms
#include "obscal/stm/imu_preintegration.h"     // ImuNoiseDensities

namespace obscal {

enum class GlobalSensorKind { kPose, kPosition };
// The body sensor b: a local odometry (addLocalPose) or an IMU (addImu).
enum class BodySensorKind { kOdometry, kImu };
// How a pose sensor's poses enter the estimate. kAbsolute: each pose against the world it shares
// with the body's (motion capture, a SLAM map, camera-from-target poses). kIncrements: only the
// increments between consecutive poses (a wheel or visual odometry, whose world drifts against the
// body's and need not be gravity-aligned: the IMU configuration F of docs/observability.md). The
// increments' noise is the random walk of local_*_noise below. kTargetCorners: the sensor is a
// camera seeing a calibration target, the world a is the target frame, and each image enters by
// the reprojection of its corners (TargetCornersAtVelocityCost), not by a pose; its target pose
// (estimateTargetPose) only initialises (docs/calibrator.md "A camera against a target").
enum class PoseResiduals { kAbsolute, kIncrements, kTargetCorners };

// The camera and target of pose_residuals kTargetCorners: the intrinsics are known (a camchain),
// the target's geometry too; pixel_sigma_px is the corner noise per image axis (Kalibr's default
// corner uncertainty is 1 px; a detector refined to subpixel is nearer 0.1-0.5 px).
struct TargetCamera {
  PinholeCamera camera;
  CalibrationTarget target;
  double pixel_sigma_px = 0.5;
};

struct CalibratorOptions {
  GlobalSensorKind global_kind = GlobalSensorKind::kPose;
  BodySensorKind body_kind = BodySensorKind::kOdometry;
  // kIncrements and kTargetCorners need an IMU body and a pose sensor (an odometry body against an odometry sensor is
  // hand-eye calibration, not built here).
  PoseResiduals pose_residuals = PoseResiduals::kAbsolute;
  // Needed for kTargetCorners (and only then).
  std::shared_ptr<const TargetCamera> target_camera;
  // The IMU's noise (Kalibr imu.yaml), used when body_kind is kImu. The defaults are those of a
  // MEMS IMU of the ADIS16448 class (EuRoC's), inflated twofold as Kalibr's users do.
  ImuNoiseDensities imu_noise{2 * 1.7e-4, 2 * 1.9e-5, 2 * 2.0e-3, 2 * 3.0e-3};

  // Prior (and the value unobservable directions are held at): the nominal extrinsic and offset.
  SE3 prior_T_bc;
  double prior_tau_bc_s = 0.0;
  // Use the data-driven initialisation (cross-correlation, hand-eye, least squares); when false the
  // prior is the initial value.
  bool initialise_from_data = true;
  double time_offset_search_min_s = -5.0;
  double time_offset_search_max_s = 5.0;
  // Seconds of overlapping data gathered before initialising.
  double initialisation_duration_s = 10.0;

  // Local odometry noise as a random walk: sigma of the increment grows with sqrt(dt). It also
  // stands for any slow drift of the two sensors' worlds against each other. With an IMU body and
  // pose_residuals kIncrements, the noise of the sensor's odometry.
  double local_rotation_noise_rad_per_sqrt_s = 1e-3;
  double local_translation_noise_m_per_sqrt_s = 2e-3;
  // Default global noise, used when a measurement comes without a covariance.
  double global_rotation_noise_rad = 2e-3;
  double global_translation_noise_m = 5e-3;
  // Where the local walk above turns: unset, about the body (the odometry drifts); set, about this
  // point of the global sensor's world as its measurements give it, m (the global world's alignment
  // drifts; NoiseLevels::world_drift_centre_a, docs/derivations.md (D117)). Estimated with the
  // levels when estimate_noise_from_data is true.
  std::optional<DriftCentre> world_drift_centre_m;
  // When true, the four levels above are only starting values: at initialisation they are
  // replaced by the levels estimated from the buffered data (noise_levels.h), and for a final
  // estimate of an odometry body by those of the whole recording when the split-half check agrees
  // with them (consistency_check; docs/calibrator.md). Tools set it false when the user gives any
  // noise level.
  bool estimate_noise_from_data = true;

  // The odometry's translation frame against its attitude: kAuto estimates it (a constant
  // rotation, RelativePoseInFrameCost) when the initial data show that the odometry's translation
  // directions disagree with its rotations by more than half the rotation tolerance and by 3 of
  // the disagreement's standard deviations (docs/derivations.md (D45)), judged only
  // when hand-eye found the initial rotation (rotation about two axes); then the extrinsic
  // rotation rests on the rotations alone.
  enum class TranslationFrame { kAuto, kSameAsAttitude, kEstimated };
  TranslationFrame odometry_translation_frame = TranslationFrame::kAuto;

  // The odometry's translation scale (an odometry body): kEstimated estimates s = 1 + a + b tau,
  // a scale error a and its drift b per minute since the first keyframe, as a nuisance of the
  // calibration (RelativePoseNuisanceCost; docs/derivations.md (D33)): a wheel radius off by a
  // percent, or the scale drift of monocular VO, would otherwise be absorbed by the lever arm.
  // kKnown takes the odometry's translation as metric.
  enum class OdometryScale { kKnown, kEstimated };
  OdometryScale odometry_scale = OdometryScale::kEstimated;

  // Run the split-half consistency check (consistency_check.h) in estimate().
  bool consistency_check = true;

  // Keyframes are at least this far apart; 0 selects the longer median sample period of the two
  // streams, so that two keyframes never share the same local samples (interpolating a slow local
  // stream at a fast global rate would make consecutive residuals correlated, and the covariance
  // optimistic), and for an IMU body at least 0.05 s. Global samples closer to the previous
  // keyframe are skipped (counted).
  double min_keyframe_spacing_s = 0.0;

  // Huber loss on the whitened global residuals (in standard deviations).
  double robust_loss_scale = 3.0;

  // A global measurement whose body time falls in a gap of the local stream longer than this is
  // rejected (counted): the local data are handled as separate segments, never interpolated across.
  double max_local_gap_s = 0.5;

  // Sliding window length in keyframes (one keyframe per global measurement).
  std::size_t window_keyframes = 100;
  // Per window solve (Ceres' default). Most solves take 2-4; a window whose residuals lie partly in
  // the robust loss's linear part converges linearly and can need 20-30 (EuRoC V1_02's last window).
  int max_iterations = 50;

  // Trust tolerances of the gate; they also set the motion-classification tolerances.
  ParameterTolerances tolerances;
};

}  // namespace obscal
