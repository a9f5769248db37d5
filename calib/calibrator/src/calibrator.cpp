// The calibrator: buffers the two streams, initialises (initialiser.h), places one keyframe per
// used global measurement in the sliding window (sliding_window.h), and gates every solve
// (calibration_gate.h): unobservable directions are pinned at the prior. Everything that depends
// on the kind of global sensor is in its model (global_sensor_model.h); the body stream is an
// odometry (local_stream.h) or an IMU (imu_stream.h).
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

  bool tryInitialiseImu(bool force) {
    std::optional<detail::ImuInitialState> state = initialiser.tryInitialiseImu(imu, pending, noise, force);
    if (!state) return false;
    tau_ref = state->tau_bc_s;
    keyframe_spacing = state->keyframe_spacing;
    noise = state->noise;
    if (options.estimate_noise_from_data) {
      std::string note;
      const NoiseLevels own = model->estimateOwnNoise(pending, noise, &note);
      if (!note.empty()) {
        noise = own;
        noise_estimated = true;
        own_noise_note = note;
      }
    }
    C_ao = state->C_ao;
    window.setGravityReference(state->g_ref_a_unit);
    initialised = true;
    return true;
  }

  bool tryInitialise(bool force) {
    if (imuBody()) return tryInitialiseImu(force);
    std::optional<detail::InitialState> state = initialiser.tryInitialise(local, pending, noise, force);
    if (!state) return false;
    T_ao = state->T_ao;
    tau_ref = state->tau_bc_s;
    keyframe_spacing = state->keyframe_spacing;
    noise = state->noise;
    noise_estimated = state->noise_estimated;
    translation_frame_free = state->translation_frame_free;
    if (translation_frame_free) window.freeTranslationFrame();
    initialised = true;
    return true;
  }

  // --- keyframes ---
  void processPending(bool flush) {
    // A keyframe waits until the local stream covers its twist window on both sides: a window cut
    // short at the newest local sample would centre the difference quotient off the keyframe and
    // turn the body velocity by omega * (the shift).
    // An IMU keyframe needs the sample after it (its rate is interpolated).
    const Timestamp margin = flush ? 0 : imuBody() ? 1 : fromSeconds(detail::LocalStream::kTwistHalfWindow + 0.01);
    while (!pending.empty()) {
      const GlobalMeasurement& m = pending.front();
      const Timestamp t_k = m.t_c_ns + fromSeconds(tau_ref);
      if (bodyEmpty() || t_k < bodyFront() || (!window.empty() && t_k <= window.newestTime())) {
        ++counts.rejected_outside_local_span;
        pending.pop_front();
        continue;
      }
      if (!window.empty() && t_k - window.newestTime() < keyframe_spacing) {
        ++counts.skipped_between_keyframes;
        pending.pop_front();
        continue;
      }
      if (bodyBack() < t_k + margin) {
        if (flush) {
          ++counts.rejected_outside_local_span;
          pending.pop_front();
          continue;
        }
        break;
      }
      addKeyframe(m, t_k);
      pending.pop_front();
    }
    trimLocal();
  }

  void addKeyframe(const GlobalMeasurement& m, Timestamp t_k) {
    if (!(imuBody() ? addImuKeyframe(m, t_k) : addOdometryKeyframe(m, t_k))) return;
    ++counts.keyframes;
    if (window.overfull()) {
      gated.solve(noise);
      window.marginalizeOldest();
      counts.marginalized = window.marginalized();
    }
  }

  bool addOdometryKeyframe(const GlobalMeasurement& m, Timestamp t_k) {
    if (local.inGap(t_k)) {
      ++counts.rejected_in_local_gap;
      return false;
    }
    const auto here = local.at(t_k);
    if (!here) {
      ++counts.rejected_outside_local_span;
      return false;
    }
    window.add(m, t_k, here->first, here->second, T_ao, noise);
    return true;
  }

  // The keyframe's starting state is imu_keyframe_start.h's.
  bool addImuKeyframe(const GlobalMeasurement& m, Timestamp t_k) {
    if (imu.gapBetween(t_k, t_k)) {
      ++counts.rejected_in_local_gap;
      return false;
    }
    const detail::ImuKeyframeStart start = detail::imuKeyframeStart(imu, window, *model, options, C_ao, m, t_k);
    window.addImuKeyframe(m, t_k, imu.at(t_k).gyro, start.x, start.increment, noise);
    return true;
  }

  void trimLocal() {
    if (!initialised) return;
    if (imuBody()) {
      // The next increment starts at the newest keyframe.
      if (!window.empty()) imu.trimBefore(window.newestTime());
      return;
    }
    // Keep the local samples that future keyframes may still need (around the next body time).
    if (local.size() < detail::LocalStream::kMinimumKept) return;
    Timestamp keep_from = window.empty() ? local.frontTime() : window.newestTime();
    if (!pending.empty()) keep_from = std::min(keep_from, pending.front().t_c_ns + fromSeconds(tau_ref));
    local.trimBefore(keep_from - fromSeconds(1.0));
  }

  // The split-half check replays the whole log twice; live tools ask for estimates often, so a
  // check is reused until the data have grown by a quarter (its rejections carried over), unless
  // a fresh one is asked for.
  void applyConsistencyCheck(CalibrationEstimate& out, ConsistencyRefresh refresh) {
    if (!options.consistency_check) {
      out.consistency.note = "not checked: switched off";
      return;
    }
    const bool stale = !last_check || log.global.size() >= last_check_size + last_check_size / 4;
    if (refresh == ConsistencyRefresh::kFresh || stale) {
      checkSplitHalfConsistency(log, decidedOptions(), out);
      last_check = out;
      last_check_size = log.global.size();
      return;
    }
    carryOverConsistency(*last_check, out);
  }

  CalibrationEstimate estimate(ConsistencyRefresh refresh) {
    CalibrationEstimate out;
    out.sensor = options.global_kind;
    if (!initialised && !tryInitialise(true)) {
      out.status = initialiser.status();
      out.counts = counts;
      return out;
    }
    // A final estimate uses every sample received; an intermediate one must not consume the newest
    // global samples still waiting for local data beyond them, or asking would change the result.
    processPending(refresh == ConsistencyRefresh::kFresh);
    if (window.size() < 2) {
      out.status = "waiting for data: fewer than 2 keyframes";
      out.counts = counts;
      return out;
    }
    GateResult result;
    try {
      result = gated.solve(noise);
    } catch (const NumericalFailure& e) {
      out.status = e.what();
      out.counts = counts;
      return out;
    }
    out.counts = counts;
    out.time_offset_search = initialiser.timeOffsetSearch();
    out.noise = noise;
    out.noise_estimated = noise_estimated;
    if (gated.lastSolve().failed) {
      out.status = gated.lastSolve().reason;
      return out;
    }
    out.valid = true;
    out.status = initialiser.status();
    if (!own_noise_note.empty()) out.status += "; " + own_noise_note;
    out.T_bc = model->extrinsic();
    out.tau_bc_s = model->timeOffsetValue();
    out.covariance = result.covariance;
    out.parameters = result.parameters;
    out.reprojection = window.reprojection();
    out.odometry_scale = gated.odometryScale();
    out.odometry_translation_frame = window.translationFrame();
    if (!gated.lastSolve().converged) {
      for (ParameterReport& p : out.parameters) {
        p.trusted = false;
        p.solver_issue = gated.lastSolve().reason;
      }
    }
    if (refresh == ConsistencyRefresh::kFresh && adoptModelOfAllData(out)) return out;
    applyConsistencyCheck(out, refresh);
    return out;
  }

  // A final estimate under the model of its whole recording where the initialisation decided it
  // from its buffer (levels from the data, a translation frame freed by kAuto) and the halves agree
  // under it (whole_recording_model.h). An adopted estimate carries its own check.
  bool adoptModelOfAllData(CalibrationEstimate& out) {
    const detail::DataDecisions decisions{
        noise_estimated,
        translation_frame_free && options.odometry_translation_frame == CalibratorOptions::TranslationFrame::kAuto};
    if (!(decisions.noise_from_data || decisions.translation_frame_freed)) return false;
    if (imuBody() || !options.consistency_check || !out.valid) return false;
    if (!detail::adoptModelOfAllData(log, decidedOptions(), decisions, T_ao, keyframe_spacing, out)) return false;
    last_check = out;
    last_check_size = log.global.size();
    return true;
  }

  // The options with the initialisation's translation-frame decision, for the calibrations the
  // engine runs on its own log.
  CalibratorOptions decidedOptions() const {
    CalibratorOptions o = options;
    o.odometry_translation_frame = translation_frame_free ? CalibratorOptions::TranslationFrame::kEstimated
                                                          : CalibratorOptions::TranslationFrame::kSameAsAttitude;
    return o;
  }

  // The checks common to global measurements (order, covariance), then buffering and logging.
  MeasurementStatus addGlobal(GlobalMeasurement m) {
    if (m.t_c_ns <= last_global_ns) {
      ++counts.rejected_out_of_order;
      return {false, "global stamp " + std::to_string(m.t_c_ns) + " ns is not after the previous one"};
    }
    if (m.covariance.size() > 0) {
      try {
        validateCovariance(m.covariance, "global measurement covariance");
      } catch (const InvalidArgument& e) {
        ++counts.rejected_bad_covariance;
        return {false, std::string(e.what())};
      }
    }
    last_global_ns = m.t_c_ns;
    // A target camera's world is the target's frame, which its corners fix (world_origin.h).
    if (options.pose_residuals != PoseResiduals::kTargetCorners) detail::moveToWorldOrigin(m, model->kind(), world_origin);
    if (options.consistency_check) log.global.push_back(m);
    pending.push_back(std::move(m));
    ++counts.global_accepted;
    if (!initialised) tryInitialise(false);
    if (initialised) processPending(false);
    return {true, {}};
  }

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

Calibrator::Calibrator(const CalibratorOptions& options) : impl_(nullptr) {
  detail::validateOptions(options);
  impl_ = std::make_unique<Impl>(options);
}

Calibrator::~Calibrator() = default;

MeasurementStatus Calibrator::addLocalPose(Timestamp t_ns, const SE3& T_ob) {
  Impl& s = *impl_;
  if (s.imuBody()) throw InvalidArgument("Calibrator: configured for an IMU body, got a local pose");
  if (!T_ob.translation().allFinite() || !T_ob.rotation().matrix().allFinite()) {
    ++s.counts.rejected_non_finite;
    return {false, "local pose is not finite"};
  }
  if (!s.local.empty() && t_ns <= s.local.backTime()) {
    ++s.counts.rejected_out_of_order;
    return {false, "local pose stamp " + std::to_string(t_ns) + " ns is not after the previous one"};
  }
  s.local.push({t_ns, T_ob});
  if (s.options.consistency_check) s.log.local.push_back({t_ns, T_ob});
  ++s.counts.local_accepted;
  if (s.initialised) s.processPending(false);
  return {true, {}};
}

MeasurementStatus Calibrator::addImu(Timestamp t_ns, const ImuSample& sample) {
  Impl& s = *impl_;
  if (!s.imuBody()) throw InvalidArgument("Calibrator: configured for a local odometry body, got an IMU sample");
  if (!sample.gyro.allFinite() || !sample.accel.allFinite()) {
    ++s.counts.rejected_non_finite;
    return {false, "IMU sample is not finite"};
  }
  if (!s.imu.empty() && t_ns <= s.imu.backTime()) {
    ++s.counts.rejected_out_of_order;
    return {false, "IMU stamp " + std::to_string(t_ns) + " ns is not after the previous one"};
  }
  s.imu.push({t_ns, sample});
  if (s.options.consistency_check) s.log.imu.push_back({t_ns, sample});
  ++s.counts.local_accepted;
  if (s.initialised) s.processPending(false);
  return {true, {}};
}

MeasurementStatus Calibrator::addGlobalPose(Timestamp t_c_ns, const SE3& T_ac, const Matrix6d* covariance) {
  Impl& s = *impl_;
  if (s.model->kind() != GlobalSensorKind::kPose) {
    throw InvalidArgument("Calibrator: configured for a global position sensor, got a pose");
  }
  if (s.options.pose_residuals == PoseResiduals::kTargetCorners) {
    throw InvalidArgument("Calibrator: configured for a camera against a target, got a pose (use addTargetCorners)");
  }
  if (!T_ac.translation().allFinite() || !T_ac.rotation().matrix().allFinite()) {
    ++s.counts.rejected_non_finite;
    return {false, "global pose is not finite"};
  }
  return s.addGlobal({t_c_ns, T_ac, Eigen::Vector3d::Zero(), covariance ? Eigen::MatrixXd(*covariance) : Eigen::MatrixXd(), {}});
}

MeasurementStatus Calibrator::addGlobalPosition(Timestamp t_c_ns, const Eigen::Vector3d& r_ca_a,
                                                const Eigen::Matrix3d* covariance) {
  Impl& s = *impl_;
  if (s.model->kind() != GlobalSensorKind::kPosition) {
    throw InvalidArgument("Calibrator: configured for a global pose sensor, got a position");
  }
  if (!r_ca_a.allFinite()) {
    ++s.counts.rejected_non_finite;
    return {false, "global position is not finite"};
  }
  return s.addGlobal({t_c_ns, SE3(), r_ca_a, covariance ? Eigen::MatrixXd(*covariance) : Eigen::MatrixXd(), {}});
}

MeasurementStatus Calibrator::addTargetCorners(Timestamp t_c_ns, const std::vector<CornerObservation>& corners) {
  Impl& s = *impl_;
  if (s.options.pose_residuals != PoseResiduals::kTargetCorners) {
    throw InvalidArgument("Calibrator: not configured for a camera against a target (pose_residuals kTargetCorners)");
  }
  std::string refusal;
  std::optional<GlobalMeasurement> m = detail::targetImageMeasurement(t_c_ns, corners, *s.options.target_camera, &refusal);
  if (!m) {
    ++s.counts.rejected_bad_target_view;
    return {false, refusal};
  }
  return s.addGlobal(std::move(*m));
}

CalibrationEstimate Calibrator::estimate(ConsistencyRefresh refresh) { return impl_->estimate(refresh); }
const MeasurementCounts& Calibrator::counts() const { return impl_->counts; }
bool Calibrator::initialised() const { return impl_->initialised; }
const CalibratorOptions& Calibrator::options() const { return impl_->options; }

}  // namespace obscal
