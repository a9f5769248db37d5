// The calibrator's state and its engine (calibrator.h's Calibrator::Impl): buffers the two streams,
// initialises (initialiser.h), places one keyframe per used global measurement in the sliding
// window (sliding_window.h), and gates every solve (calibration_gate.h): unobservable directions
// are pinned at the prior. Everything that depends on the kind of global sensor is in its model
// (global_sensor_model.h); the body stream is an odometry (local_stream.h) or an IMU
// (imu_stream.h). The public API and its intake checks are in calibrator.cpp, the streaming
// engine in calibrator_stream.cpp, the estimate in calibrator_estimate.cpp.
#pragma once

#include "obscal/calib/calibrator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "gated_solver.h"
#include "global_sensor_model.h"
#include "imu_keyframe_start.h"
#include "imu_stream.h"
#include "initialiser.h"
#include "local_stream.h"
#include "whole_recording_model.h"
#include "options_validation.h"
#include "sliding_window.h"
#include "target_image_measurement.h"
#include "world_origin.h"
#include "obscal/calib/consistency_check.h"
#include "obscal/calib/measurement_log.h"
#include "obscal/calib/cost_functions.h"
#include "obscal/core/errors.h"

namespace obscal {

struct Calibrator::Impl {
  explicit Impl(const CalibratorOptions& o)
      : options(o),
        model(detail::GlobalSensorModel::make(options)),
        local(o.max_local_gap_s),
        imu(o.max_local_gap_s),
        initialiser(options, *model),
        window(options, *model),
        gated(options, *model, window) {
    noise = {o.local_rotation_noise_rad_per_sqrt_s, o.local_translation_noise_m_per_sqrt_s, o.global_rotation_noise_rad,
             o.global_translation_noise_m};
    noise.world_drift_centre_a = o.world_drift_centre_m;  // moved with the world's origin (addGlobal)
    if (imuBody()) {
      // The body's levels are the IMU's: the attitude and velocity random walks of its white noise.
      noise.local_rotation_rad_per_sqrt_s = o.imu_noise.gyroscope_noise_density;
      noise.local_translation_m_per_sqrt_s = o.imu_noise.accelerometer_noise_density;
    }
    if (o.target_camera) noise.pixel_sigma_px = o.target_camera->pixel_sigma_px;
    log.sensor = model->kind();
    log.body = o.body_kind;
  }

  bool imuBody() const { return options.body_kind == BodySensorKind::kImu; }
  bool bodyEmpty() const { return imuBody() ? imu.empty() : local.empty(); }
  Timestamp bodyFront() const { return imuBody() ? imu.frontTime() : local.frontTime(); }
  Timestamp bodyBack() const { return imuBody() ? imu.backTime() : local.backTime(); }

  // --- streaming (calibrator_stream.cpp) ---
  bool tryInitialiseImu(bool force);
  bool tryInitialise(bool force);
  // Places the pending global measurements as keyframes once the body stream covers them.
  void processPending(bool flush);
  void addKeyframe(const GlobalMeasurement& m, Timestamp t_k);
  bool addOdometryKeyframe(const GlobalMeasurement& m, Timestamp t_k);
  // The keyframe's starting state is imu_keyframe_start.h's.
  bool addImuKeyframe(const GlobalMeasurement& m, Timestamp t_k);
  void trimLocal();
  // The checks common to global measurements (order, covariance), then buffering and logging.
  MeasurementStatus addGlobal(GlobalMeasurement m);

  // --- the estimate (calibrator_estimate.cpp) ---
  CalibrationEstimate estimate(ConsistencyRefresh refresh);
  // The split-half check replays the whole log twice; live tools ask for estimates often, so a
  // check is reused until the data have grown by a quarter (its rejections carried over), unless
  // a fresh one is asked for.
  void applyConsistencyCheck(CalibrationEstimate& out, ConsistencyRefresh refresh);
  // A final estimate under the model of its whole recording where the initialisation decided it
  // from its buffer (levels from the data, a translation frame freed by kAuto) and the halves agree
  // under it (whole_recording_model.h). An adopted estimate carries its own check.
  bool adoptModelOfAllData(CalibrationEstimate& out);
  // The options with the initialisation's translation-frame decision, for the calibrations the
  // engine runs on its own log.
  CalibratorOptions decidedOptions() const;

  CalibratorOptions options;
  std::unique_ptr<detail::GlobalSensorModel> model;
  MeasurementCounts counts;
  detail::LocalStream local;
  detail::ImuStream imu;
  detail::GlobalMeasurements pending;  // global measurements not yet placed in the window
  detail::Initialiser initialiser;
  detail::SlidingWindow window;
  detail::GatedSolver gated;
  bool initialised = false;
  SE3 T_ao;
  SO3 C_ao;  // IMU body: the dead-reckoned attitude's frame in a, at initialisation
  double tau_ref = 0.0;  // the initial offset: keyframes are placed at t_c + tau_ref
  Timestamp keyframe_spacing = 0;
  NoiseLevels noise;  // the levels in use: configured, then estimated at initialisation
  bool noise_estimated = false;
  std::string own_noise_note;  // what estimateOwnNoise found, for the status
  bool translation_frame_free = false;
  Timestamp last_global_ns = std::numeric_limits<Timestamp>::min();
  std::optional<Eigen::Vector3d> world_origin;  // in the global sensor's world (world_origin.h)
  MeasurementLog log;  // every accepted measurement, for the consistency check
  std::optional<CalibrationEstimate> last_check;
  std::size_t last_check_size = 0;
};

}  // namespace obscal
