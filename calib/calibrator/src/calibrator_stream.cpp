// The calibrator's streaming engine (calibrator_impl.h): initialisation, keyframes placed from the
// pending global measurements, trimming the body stream, and the common intake of global samples.
#include "calibrator_impl.h"

namespace obscal {

bool Calibrator::Impl::tryInitialiseImu(bool force) {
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

bool Calibrator::Impl::tryInitialise(bool force) {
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

void Calibrator::Impl::processPending(bool flush) {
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

void Calibrator::Impl::addKeyframe(const GlobalMeasurement& m, Timestamp t_k) {
  if (!(imuBody() ? addImuKeyframe(m, t_k) : addOdometryKeyframe(m, t_k))) return;
  ++counts.keyframes;
  if (window.overfull()) {
    gated.solve(noise);
    window.marginalizeOldest();
    counts.marginalized = window.marginalized();
  }
}

bool Calibrator::Impl::addOdometryKeyframe(const GlobalMeasurement& m, Timestamp t_k) {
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

bool Calibrator::Impl::addImuKeyframe(const GlobalMeasurement& m, Timestamp t_k) {
  if (imu.gapBetween(t_k, t_k)) {
    ++counts.rejected_in_local_gap;
    return false;
  }
  const detail::ImuKeyframeStart start = detail::imuKeyframeStart(imu, window, *model, options, C_ao, m, t_k);
  window.addImuKeyframe(m, t_k, imu.at(t_k).gyro, start.x, start.increment, noise);
  return true;
}

void Calibrator::Impl::trimLocal() {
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

MeasurementStatus Calibrator::Impl::addGlobal(GlobalMeasurement m) {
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
  if (options.pose_residuals != PoseResiduals::kTargetCorners) {
    const bool first = !world_origin;
    detail::moveToWorldOrigin(m, model->kind(), world_origin);
    // A configured centre is in the world as measured; the levels in use are in the moved world.
    if (first && noise.world_drift_centre_a) noise.world_drift_centre_a->position -= *world_origin;
  }
  if (options.consistency_check) log.global.push_back(m);
  pending.push_back(std::move(m));
  ++counts.global_accepted;
  if (!initialised) tryInitialise(false);
  if (initialised) processPending(false);
  return {true, {}};
}

}  // namespace obscal
