#include "obscal/calib/calibrator.h"

#include <algorithm>
#include <array>
#include <deque>
#include <optional>
#include <set>
#include <sstream>

#include <ceres/ceres.h>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <Eigen/SVD>

#include "calibration_pin.h"
#include "factor.h"
#include "marginalization.h"
#include "translation_frame.h"
#include "obscal/calib/calibration_gate.h"
#include "obscal/calib/consistency_check.h"
#include "obscal/calib/measurement_log.h"
#include "obscal/calib/cost_functions.h"
#include "obscal/core/ceres_manifolds.h"
#include "obscal/core/errors.h"
#include "obscal/core/trajectory.h"
#include "obscal/initialization/alignment.h"
#include "obscal/initialization/extrinsic_rotation.h"
#include "obscal/initialization/time_offset.h"
#include "obscal/observability/motion_classes.h"
#include "obscal/observability/null_directions.h"

namespace obscal {
namespace {

const Se3Manifold kSe3Manifold;

struct GlobalSample {
  Timestamp t_c_ns = 0;
  SE3 T_ac;                 // pose sensor
  Eigen::Vector3d r_ca_a;   // position sensor
  Eigen::MatrixXd covariance;  // empty: none given, the noise level in use applies
};

struct Keyframe {
  Timestamp t_k_ns = 0;
  std::array<double, 7> pose{};  // T_ab_k, layout of Se3Manifold
  SE3 T_ob;                      // odometry pose at t_k
  BodyTwist twist;               // odometry twist at t_k
  detail::Factor global;
  detail::Factor odometry;       // to the previous keyframe; empty for the first or after marginalisation
};

void validateOptions(const CalibratorOptions& o) {
  auto positive = [](double v, const char* name) {
    if (!(v > 0.0) || !std::isfinite(v)) throw InvalidArgument(std::string("CalibratorOptions.") + name + " must be positive");
  };
  positive(o.local_rotation_noise_rad_per_sqrt_s, "local_rotation_noise_rad_per_sqrt_s");
  positive(o.local_translation_noise_m_per_sqrt_s, "local_translation_noise_m_per_sqrt_s");
  positive(o.global_rotation_noise_rad, "global_rotation_noise_rad");
  positive(o.global_translation_noise_m, "global_translation_noise_m");
  positive(o.robust_loss_scale, "robust_loss_scale");
  positive(o.tolerances.rotation_rad, "tolerances.rotation_rad");
  positive(o.tolerances.translation_m, "tolerances.translation_m");
  positive(o.tolerances.time_s, "tolerances.time_s");
  positive(o.initialisation_duration_s, "initialisation_duration_s");
  positive(o.max_local_gap_s, "max_local_gap_s");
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

}  // namespace

struct Calibrator::Impl {
  explicit Impl(const CalibratorOptions& o) : options(o) {
    toParameters(o.prior_T_bc, T_bc.data());
    noise = {o.local_rotation_noise_rad_per_sqrt_s, o.local_translation_noise_m_per_sqrt_s, o.global_rotation_noise_rad,
             o.global_translation_noise_m};
    toParameters(o.prior_T_bc, prior_T_bc.data());
    lever = o.prior_T_bc.translation();
    tau[0] = o.prior_tau_bc_s;
  }

  bool positionSensor() const { return options.global_kind == GlobalSensorKind::kPosition; }

  // --- calibration blocks ---
  std::vector<detail::Block> calibrationBlocks() {
    std::vector<detail::Block> blocks;
    if (positionSensor()) {
      blocks.push_back({lever.data(), 3, 3, nullptr});
    } else {
      blocks.push_back({T_bc.data(), 7, 6, &kSe3Manifold});
    }
    blocks.push_back({tau, 1, 1, nullptr});
    return blocks;
  }
  detail::Block poseBlock(Keyframe& kf) { return {kf.pose.data(), 7, 6, &kSe3Manifold}; }

  // --- local odometry lookup: pose and body twist at any covered time ---
  // The twist is a central difference over +-kTwistHalfWindow (shortened near the ends of the
  // buffer): wide enough that pose noise of the odometry does not dominate it (differencing
  // neighbouring samples would amplify it by the sample rate), short enough for the first-order
  // time shift it feeds.
  static constexpr double kTwistHalfWindow = 0.1;

  SE3 localPoseAt(Timestamp t) const {
    const auto it = std::lower_bound(local.begin(), local.end(), t,
                                     [](const StampedPose& p, Timestamp v) { return p.t_ns < v; });
    const std::size_t i = static_cast<std::size_t>(it - local.begin());
    const std::size_t first = i >= 3 ? i - 3 : 0;
    const std::size_t last = std::min(local.size(), i + 3);
    const Trajectory neighbourhood(std::vector<StampedPose>(local.begin() + static_cast<std::ptrdiff_t>(first),
                                                            local.begin() + static_cast<std::ptrdiff_t>(last)));
    return neighbourhood.poseAt(t);
  }

  // True when t falls between two local samples further apart than max_local_gap_s.
  bool inLocalGap(Timestamp t) const {
    const auto after = std::lower_bound(local.begin(), local.end(), t,
                                        [](const StampedPose& p, Timestamp v) { return p.t_ns < v; });
    if (after == local.begin() || after == local.end()) return false;
    return toSeconds(after->t_ns - std::prev(after)->t_ns) > options.max_local_gap_s;
  }

  std::optional<std::pair<SE3, BodyTwist>> localAt(Timestamp t) const {
    if (local.size() < 2 || t < local.front().t_ns || t > local.back().t_ns) return std::nullopt;
    const Timestamp h = fromSeconds(kTwistHalfWindow);
    const Timestamp before = std::max(local.front().t_ns, t - h);
    const Timestamp after = std::min(local.back().t_ns, t + h);
    const SE3 T = localPoseAt(t);
    const SE3 T_before = localPoseAt(before);
    const SE3 T_after = localPoseAt(after);
    const double span = toSeconds(after - before);
    BodyTwist twist;
    if (span > 0.0) {
      twist.omega_ba_b = (T_before.rotation().inverse() * T_after.rotation()).Log() / span;
      twist.v_ba_b = T.rotation().matrix().transpose() * (T_after.translation() - T_before.translation()) / span;
    }
    return std::make_pair(T, twist);
  }

  // --- initialisation ---
  bool tryInitialise(bool force) {
    if (local.size() < 2 || pending.size() < 2) {
      status = "waiting for data: need local and global measurements";
      return false;
    }
    const double overlap_s = bestShiftOverlap();
    if (!force && overlap_s < options.initialisation_duration_s) {
      status = "waiting for data: " + std::to_string(overlap_s) +
               " s of data overlap at the best time offset in the search range so far";
      return false;
    }
    // A refused search is retried once the global data have grown by a quarter (a search costs up
    // to a few hundred ms), until estimate() forces the initialisation.
    if (!force && pending.size() < next_initialisation_size) return false;
    const Trajectory local_traj(std::vector<StampedPose>(local.begin(), local.end()));
    double tau_init = options.prior_tau_bc_s;
    SO3 C_bc = options.prior_T_bc.rotation();
    std::ostringstream notes;
    AlignmentEstimate alignment;
    // The translation frame can only be told from the extrinsic rotation when the rotations alone
    // determine the latter (hand-eye: rotation about two axes).
    bool rotation_from_hand_eye = false;
    if (positionSensor()) {
      std::vector<StampedPosition> positions;
      for (const GlobalSample& s : pending) positions.push_back({s.t_c_ns, s.r_ca_a});
      if (options.initialise_from_data) {
        const TimeOffsetEstimate t = estimateTimeOffsetFromSpeeds(
            local_traj, positions, {options.time_offset_search_min_s, options.time_offset_search_max_s});
        time_offset_search = t;
        if (!force && mayResolveWithMoreData(t)) return false;
        tau_init = initialOffset(t, notes, "speed");
      }
      alignment = estimateAlignmentAndLeverArm(local_traj, positions, tau_init);
    } else {
      std::vector<StampedPose> globals;
      for (const GlobalSample& s : pending) globals.push_back({s.t_c_ns, s.T_ac});
      const Trajectory global_traj(std::move(globals));
      if (options.initialise_from_data) {
        const TimeOffsetEstimate t = estimateTimeOffsetFromRotationRates(
            local_traj, global_traj, {options.time_offset_search_min_s, options.time_offset_search_max_s});
        time_offset_search = t;
        if (!force && mayResolveWithMoreData(t)) return false;
        tau_init = initialOffset(t, notes, "rotation-rate");
        const RotationEstimate r = estimateExtrinsicRotation(local_traj, global_traj, tau_init);
        if (r.ok) {
          C_bc = r.C_bc;
          rotation_from_hand_eye = true;
          notes << "; rotation: hand-eye";
        } else if (const auto from_paths = rotationFromPathAlignment(local_traj, tau_init)) {
          C_bc = *from_paths;
          notes << "; rotation: from the aligned paths (hand-eye: " << r.reason << ")";
        } else {
          notes << "; rotation: prior (" << r.reason << ")";
        }
      }
      alignment = estimateAlignmentAndTranslation(local_traj, global_traj, tau_init, C_bc);
      if (options.odometry_translation_frame == CalibratorOptions::TranslationFrame::kEstimated) {
        translation_frame_free = true;
      } else if (alignment.ok && rotation_from_hand_eye &&
                 options.odometry_translation_frame == CalibratorOptions::TranslationFrame::kAuto) {
        if (const auto angle = translationFrameDisagreement(local_traj, SE3(C_bc, alignment.T_bc.translation()), tau_init);
            angle && *angle > 0.5 * options.tolerances.rotation_rad) {
          translation_frame_free = true;
          notes << "; the odometry's translation directions disagree with its rotations by " << *angle * 180.0 / M_PI
                << " deg: its translation frame is estimated, the extrinsic rotation rests on the rotations";
        }
      }
    }
    if (!alignment.ok) {
      status = "initialisation refused: " + alignment.reason + " (" + notes.str() + ")";
      return false;
    }
    T_ao = alignment.T_ao;
    tau_ref = tau_init;
    tau[0] = tau_init;
    if (positionSensor()) {
      lever = options.initialise_from_data ? alignment.T_bc.translation() : options.prior_T_bc.translation();
    } else {
      const SE3 T_bc_init(C_bc, options.initialise_from_data ? alignment.T_bc.translation()
                                                             : options.prior_T_bc.translation());
      toParameters(T_bc_init, T_bc.data());
    }
    keyframe_spacing = options.min_keyframe_spacing_s > 0.0 ? fromSeconds(options.min_keyframe_spacing_s)
                                                              : std::max(medianPeriod(local), medianPeriod(pending));
    if (options.estimate_noise_from_data) notes << "; " << estimateNoise();
    initialised = true;
    status = "initialised (" + notes.str() + ")";
    return true;
  }

  // The longest overlap of the two buffered spans over time offsets in the search range: the
  // overlap is piecewise linear in tau, so its maximum lies at a range bound or where an end of
  // one span meets the same end of the other.
  double bestShiftOverlap() const {
    const double l0 = toSeconds(local.front().t_ns), l1 = toSeconds(local.back().t_ns);
    const double g0 = toSeconds(pending.front().t_c_ns), g1 = toSeconds(pending.back().t_c_ns);
    const double lo = options.time_offset_search_min_s, hi = options.time_offset_search_max_s;
    double best = -std::numeric_limits<double>::infinity();
    for (double shift : {lo, hi, l0 - g0, l1 - g1}) {
      shift = std::clamp(shift, lo, hi);
      best = std::max(best, std::min(l1, g1 + shift) - std::max(l0, g0 + shift));
    }
    return best;
  }

  // Refusals that more data can lift (a short or ambiguous correlation); waits for a quarter more.
  // The evidence test counts one independent sample per correlation time of the signals, which for
  // smooth motion is several seconds and grows with the data: past kWeakEvidenceOverlaps times the
  // initialisation duration, a unique peak of correlation at least kWeakEvidenceMinCorrelation is
  // taken (acceptWeakEvidence) and the solve refines it.
  static constexpr double kWeakEvidenceOverlaps = 1.5;
  bool mayResolveWithMoreData(const TimeOffsetEstimate& t) {
    const bool waitable = t.refusal == TimeOffsetRefusal::kOverlapTooShort ||
                          (t.refusal == TimeOffsetRefusal::kEvidenceTooWeak && !acceptWeakEvidence(t)) ||
                          t.refusal == TimeOffsetRefusal::kPeakAmbiguous;
    if (!waitable) return false;
    next_initialisation_size = pending.size() + pending.size() / 4;
    status = "waiting for data: the time-offset search needs more (" + t.reason + ")";
    return true;
  }

  static constexpr double kWeakEvidenceMinCorrelation = 0.9;
  bool acceptWeakEvidence(const TimeOffsetEstimate& t) const {
    return t.refusal == TimeOffsetRefusal::kEvidenceTooWeak && t.peak && t.peak->ncc >= kWeakEvidenceMinCorrelation &&
           bestShiftOverlap() >= kWeakEvidenceOverlaps * options.initialisation_duration_s;
  }

  // The initial offset from a search: its estimate, a weak but unique peak (see above), or the prior.
  double initialOffset(const TimeOffsetEstimate& t, std::ostream& notes, const char* signal) const {
    if (t.ok) {
      notes << "time offset: from " << signal << " correlation";
      return t.tau_bc_s;
    }
    if (acceptWeakEvidence(t)) {
      notes << "time offset: from " << signal << " correlation, weak evidence (" << t.reason << ")";
      return std::clamp(t.peak->tau_bc_s, options.time_offset_search_min_s, options.time_offset_search_max_s);
    }
    notes << "time offset: prior (" << t.reason << ")";
    return options.prior_tau_bc_s;
  }

  template <typename Samples>
  static Timestamp medianPeriod(const Samples& samples) {
    std::vector<Timestamp> periods;
    for (std::size_t k = 1; k < samples.size(); ++k) periods.push_back(stampOf(samples[k]) - stampOf(samples[k - 1]));
    if (periods.empty()) return 0;
    std::nth_element(periods.begin(), periods.begin() + static_cast<std::ptrdiff_t>(periods.size() / 2), periods.end());
    return periods[periods.size() / 2];
  }
  static Timestamp stampOf(const StampedPose& p) { return p.t_ns; }
  static Timestamp stampOf(const GlobalSample& s) { return s.t_c_ns; }

  // Replaces the configured noise levels by those of the buffered data (noise_levels.h), on the
  // keyframes the buffer will give, at the initial extrinsic and time offset. Returns a note.
  std::string estimateNoise() {
    std::vector<NoiseSample> samples;
    for (const GlobalSample& s : pending) {
      const Timestamp t_b = s.t_c_ns + fromSeconds(tau_ref);
      if (t_b < local.front().t_ns || t_b > local.back().t_ns || inLocalGap(t_b)) continue;
      if (!samples.empty() && s.t_c_ns - samples.back().t_ns < keyframe_spacing) continue;
      samples.push_back({s.t_c_ns, localPoseAt(t_b), s.T_ac, s.r_ca_a});
    }
    if (samples.size() < kMinimumNoiseSamples) {
      return "noise levels: as configured (" + std::to_string(samples.size()) + " samples are too few to estimate them)";
    }
    const NoiseLevels given = noise;
    noise = positionSensor() ? estimatePositionNoiseLevels(samples, T_ao, lever, given)
                             : estimatePoseNoiseLevels(samples, se3FromParameters(T_bc.data()));
    noise_estimated = true;
    std::ostringstream note;
    note << "noise levels from the data: local " << noise.local_rotation_rad_per_sqrt_s << " rad/sqrt(s), "
         << noise.local_translation_m_per_sqrt_s << " m/sqrt(s); global " << noise.global_rotation_rad << " rad, "
         << noise.global_translation_m << " m";
    return note.str();
  }

  Eigen::MatrixXd defaultGlobalCovariance() const {
    if (positionSensor()) return Eigen::Matrix3d::Identity() * std::pow(noise.global_translation_m, 2);
    return globalPoseCovariance(noise.global_rotation_rad, noise.global_translation_m);
  }

  // When hand-eye fails (too little rotation), the odometry frame is aligned to the world by the
  // sensors' paths (positions, as for a GPS; the lever arm barely matters at that stage), and then
  // C_bc = mean of C_ob^T C_ao^T C_ac: this fixes every rotation direction the paths determine.
  std::optional<SO3> rotationFromPathAlignment(const Trajectory& local_traj, double tau_bc_s) const {
    std::vector<StampedPosition> positions;
    for (const GlobalSample& s : pending) positions.push_back({s.t_c_ns, s.T_ac.translation()});
    const AlignmentEstimate paths = estimateAlignmentAndLeverArm(local_traj, positions, tau_bc_s);
    if (!paths.ok) return std::nullopt;
    Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
    for (const GlobalSample& s : pending) {
      const Timestamp t_b = s.t_c_ns + fromSeconds(tau_bc_s);
      if (!local_traj.contains(t_b)) continue;
      sum += (local_traj.poseAt(t_b).rotation().inverse() * paths.T_ao.rotation().inverse() * s.T_ac.rotation()).matrix();
    }
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(sum, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d R = svd.matrixU() * svd.matrixV().transpose();
    if (R.determinant() < 0) return std::nullopt;
    return SO3::fromMatrix(R);
  }

  // The angle between the odometry's translation frame and its attitude (translation_frame.h), on
  // body-frame increments over ~0.5 s steps of the buffered data. V1_02's VIO shows 1.5 deg here
  // against 0.2 deg from its rotations.
  std::optional<double> translationFrameDisagreement(const Trajectory& local_traj, const SE3& T_bc_init,
                                                     double tau_bc_s) const {
    const Timestamp step = fromSeconds(0.5);
    const SE3 T_cb = T_bc_init.inverse();
    std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> increments;  // (odometry, global)
    std::optional<std::pair<SE3, SE3>> previous;  // (T_ob, T_ab) at the previous step
    Timestamp previous_t = 0;
    for (const GlobalSample& s : pending) {
      if (previous && s.t_c_ns - previous_t < step) continue;
      const Timestamp t_b = s.t_c_ns + fromSeconds(tau_bc_s);
      if (!local_traj.contains(t_b)) continue;
      const SE3 T_ob = local_traj.poseAt(t_b);
      const SE3 T_ab = s.T_ac * T_cb;
      if (previous) {
        increments.emplace_back((previous->first.inverse() * T_ob).translation(),
                                (previous->second.inverse() * T_ab).translation());
      }
      previous = std::make_pair(T_ob, T_ab);
      previous_t = s.t_c_ns;
    }
    return detail::translationFrameAngle(increments);
  }

  // --- keyframes ---
  void processPending(bool flush) {
    // A keyframe waits until the local stream covers its twist window on both sides: a window cut
    // short at the newest local sample would centre the difference quotient off the keyframe and
    // turn the body velocity by omega * (the shift).
    const Timestamp margin = flush ? 0 : fromSeconds(kTwistHalfWindow + 0.01);
    while (!pending.empty()) {
      const GlobalSample& s = pending.front();
      const Timestamp t_k = s.t_c_ns + fromSeconds(tau_ref);
      if (t_k < local.front().t_ns || (!window.empty() && t_k <= window.back()->t_k_ns)) {
        ++counts.rejected_outside_local_span;
        pending.pop_front();
        continue;
      }
      if (!window.empty() && t_k - window.back()->t_k_ns < keyframe_spacing) {
        ++counts.skipped_between_keyframes;
        pending.pop_front();
        continue;
      }
      if (local.back().t_ns < t_k + margin) {
        if (flush) {
          ++counts.rejected_outside_local_span;
          pending.pop_front();
          continue;
        }
        break;
      }
      addKeyframe(s, t_k);
      pending.pop_front();
    }
    trimLocal();
  }

  void addKeyframe(const GlobalSample& s, Timestamp t_k) {
    if (inLocalGap(t_k)) {
      ++counts.rejected_in_local_gap;
      return;
    }
    const auto here = localAt(t_k);
    if (!here) {
      ++counts.rejected_outside_local_span;
      return;
    }
    auto kf = std::make_unique<Keyframe>();
    kf->t_k_ns = t_k;
    kf->T_ob = here->first;
    if (window.empty()) {
      toParameters(T_ao * kf->T_ob, kf->pose.data());
    } else {
      const Keyframe& prev = *window.back();
      const SE3 increment = prev.T_ob.inverse() * kf->T_ob;
      toParameters(se3FromParameters(prev.pose.data()) * increment, kf->pose.data());
      const double dt = toSeconds(t_k - prev.t_k_ns);
      Vector6d variances;
      variances << Eigen::Vector3d::Constant(std::pow(noise.local_rotation_rad_per_sqrt_s, 2) * dt + 1e-12),
          Eigen::Vector3d::Constant(std::pow(noise.local_translation_m_per_sqrt_s, 2) * dt + 1e-12);
      kf->odometry.blocks = {{window.back()->pose.data(), 7, 6, &kSe3Manifold}, poseBlock(*kf)};
      if (translation_frame_free) {
        kf->odometry.cost = std::make_shared<RelativePoseInFrameCost>(increment, variances.asDiagonal().toDenseMatrix());
        kf->odometry.blocks.push_back({translation_frame, 3, 3, nullptr});
      } else {
        kf->odometry.cost = std::make_shared<RelativePoseCost>(increment, variances.asDiagonal().toDenseMatrix());
      }
    }
    const std::vector<detail::Block> calib = calibrationBlocks();
    const Eigen::MatrixXd covariance = s.covariance.size() > 0 ? s.covariance : defaultGlobalCovariance();
    if (positionSensor()) {
      kf->global.cost = std::make_shared<GlobalPositionCost>(s.r_ca_a, covariance, here->second, s.t_c_ns, t_k);
    } else {
      kf->global.cost = std::make_shared<GlobalPoseCost>(s.T_ac, covariance, here->second, s.t_c_ns, t_k);
    }
    kf->global.blocks = {poseBlock(*kf), calib[0], calib[1]};
    kf->global.robust = true;
    kf->twist = here->second;
    window.push_back(std::move(kf));
    ++counts.keyframes;

    const std::size_t batch = std::max<std::size_t>(1, options.window_keyframes / 2);
    if (window.size() > options.window_keyframes + batch) {
      solveGated();
      marginalizeOldest(batch);
    }
  }

  void trimLocal() {
    // Keep the local samples that future keyframes may still need (around the next body time).
    if (!initialised || local.size() < 8) return;
    Timestamp keep_from = window.empty() ? local.front().t_ns : window.back()->t_k_ns;
    if (!pending.empty()) keep_from = std::min(keep_from, pending.front().t_c_ns + fromSeconds(tau_ref));
    keep_from -= fromSeconds(1.0);
    while (local.size() > 8 && local[4].t_ns < keep_from) local.pop_front();
  }

  void marginalizeOldest(std::size_t count) {
    std::vector<detail::Factor> factors;
    std::set<const double*> removed;
    for (std::size_t k = 0; k < count; ++k) {
      Keyframe& kf = *window[k];
      removed.insert(kf.pose.data());
      factors.push_back(kf.global);
      if (kf.odometry.cost) factors.push_back(kf.odometry);
    }
    for (std::size_t k = 0; k < count; ++k) {
      marginalized_motion.push_back({window[k]->t_k_ns, se3FromParameters(window[k]->pose.data()), window[k]->twist});
    }
    Keyframe& first_kept = *window[count];
    if (first_kept.odometry.cost) factors.push_back(first_kept.odometry);
    if (prior) factors.push_back(*prior);
    prior = detail::marginalize(factors, removed, options.robust_loss_scale);
    first_kept.odometry = {};
    window.erase(window.begin(), window.begin() + static_cast<std::ptrdiff_t>(count));
    counts.marginalized += count;
  }

  // --- solving ---
  std::vector<detail::Factor> windowFactors() const {
    std::vector<detail::Factor> factors;
    for (const auto& kf : window) {
      factors.push_back(kf->global);
      if (kf->odometry.cost) factors.push_back(kf->odometry);
    }
    if (prior) factors.push_back(*prior);
    return factors;
  }

  // Adds the factors (and, optionally, the pins) to a fresh problem; returns its residual blocks
  // without the pins, for evaluating the information.
  std::vector<ceres::ResidualBlockId> buildProblem(ceres::Problem& problem, bool with_pins) {
    std::vector<ceres::ResidualBlockId> ids;
    for (const detail::Factor& f : windowFactors()) {
      std::vector<double*> blocks;
      for (const detail::Block& b : f.blocks) blocks.push_back(b.data);
      ceres::LossFunction* loss = f.robust ? new ceres::HuberLoss(options.robust_loss_scale) : nullptr;
      ids.push_back(problem.AddResidualBlock(f.cost.get(), loss, blocks));
    }
    for (const auto& kf : window) problem.SetManifold(kf->pose.data(), const_cast<Se3Manifold*>(&kSe3Manifold));
    // The time offset never leaves the search range the user gave.
    problem.SetParameterLowerBound(tau, 0, options.time_offset_search_min_s);
    problem.SetParameterUpperBound(tau, 0, options.time_offset_search_max_s);
    if (!positionSensor()) problem.SetManifold(T_bc.data(), const_cast<Se3Manifold*>(&kSe3Manifold));
    if (with_pins && !held.empty()) {
      std::vector<detail::Block> calib = calibrationBlocks();
      std::vector<std::vector<double>> prior_values;
      if (positionSensor()) {
        const Eigen::Vector3d r = options.prior_T_bc.translation();
        prior_values.push_back({r.x(), r.y(), r.z()});
      } else {
        prior_values.emplace_back(prior_T_bc.begin(), prior_T_bc.end());
      }
      prior_values.push_back({options.prior_tau_bc_s});
      pin = std::make_shared<detail::CalibrationPinCost>(calib, prior_values, held, held_scale);
      problem.AddResidualBlock(pin.get(), nullptr, {calib[0].data, calib[1].data});
    }
    return ids;
  }

  void solve(int iterations) {
    ceres::Problem::Options problem_options;
    problem_options.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    problem_options.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    ceres::Problem problem(problem_options);
    buildProblem(problem, true);
    ceres::Solver::Options solver_options;
    solver_options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
    solver_options.max_num_iterations = iterations;
    solver_options.num_threads = 1;
    solver_options.logging_type = ceres::SILENT;
    solver_options.function_tolerance = 1e-10;
    ceres::Solver::Summary summary;
    ceres::Solve(solver_options, &problem, &summary);
    normaliseQuaternions();
    last_solve = SolveOutcome{};
    if (!summary.IsSolutionUsable() || !std::isfinite(summary.final_cost)) {
      last_solve.failed = true;
      last_solve.reason = "the solver failed: " + summary.message;
    } else if (summary.termination_type == ceres::NO_CONVERGENCE && !stalled(summary)) {
      last_solve.converged = false;
      last_solve.reason = "the solver did not converge in " + std::to_string(iterations) + " iterations";
    }
  }

  // At the iteration limit, a solve whose last step changed the cost by less than this fraction is
  // creeping along a flat valley, not still descending: its estimate is usable (EuRoC V1_02's final
  // solve changes its rotation by 0.001 deg over 80 more iterations).
  static constexpr double kStalledCostChange = 1e-6;

  static bool stalled(const ceres::Solver::Summary& summary) {
    for (auto it = summary.iterations.rbegin(); it != summary.iterations.rend(); ++it) {
      if (it->step_is_successful) return std::abs(it->cost_change) <= kStalledCostChange * std::max(it->cost, 1e-300);
    }
    return false;
  }

  struct SolveOutcome {
    bool failed = false;     // no usable solution: the estimate is invalid
    bool converged = true;   // usable, but stopped at the iteration limit: nothing is trusted
    std::string reason;
  };

  void normaliseQuaternions() {
    auto normalise = [](double* q) { Eigen::Map<Eigen::Vector4d>(q).normalize(); };
    for (auto& kf : window) normalise(kf->pose.data());
    normalise(T_bc.data());
  }

  // Marginal information of the calibration (Schur complement of the body poses), tangent order
  // of calibration_gate.h, from the window and the prior, without the pins.
  Eigen::MatrixXd calibrationInformation() {
    ceres::Problem::Options problem_options;
    problem_options.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    problem_options.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    ceres::Problem problem(problem_options);
    ceres::Problem::EvaluateOptions evaluate;
    evaluate.residual_blocks = buildProblem(problem, false);
    for (const auto& kf : window) evaluate.parameter_blocks.push_back(kf->pose.data());
    if (translation_frame_free) evaluate.parameter_blocks.push_back(translation_frame);  // a nuisance, eliminated
    for (const detail::Block& b : calibrationBlocks()) evaluate.parameter_blocks.push_back(b.data);
    ceres::CRSMatrix crs;
    double cost = 0.0;
    if (!problem.Evaluate(evaluate, &cost, nullptr, nullptr, &crs) || !std::isfinite(cost)) {
      throw NumericalFailure("the calibration's information could not be evaluated (non-finite residuals)");
    }

    std::vector<Eigen::Triplet<double>> triplets;
    for (int row = 0; row < crs.num_rows; ++row) {
      for (int k = crs.rows[row]; k < crs.rows[row + 1]; ++k) triplets.emplace_back(row, crs.cols[k], crs.values[k]);
    }
    Eigen::SparseMatrix<double> J(crs.num_rows, crs.num_cols);
    J.setFromTriplets(triplets.begin(), triplets.end());
    const Eigen::SparseMatrix<double> H = J.transpose() * J;
    const int n_calib = positionSensor() ? 4 : 7;
    const int n_body = crs.num_cols - n_calib;
    Eigen::SparseMatrix<double> H_nn = H.topLeftCorner(n_body, n_body);
    const Eigen::MatrixXd H_nc = Eigen::MatrixXd(H.topRightCorner(n_body, n_calib));
    const Eigen::MatrixXd H_cc = Eigen::MatrixXd(H.bottomRightCorner(n_calib, n_calib));
    // Ridge of 1e-12 of the largest diagonal keeps the elimination defined if a body direction is
    // unconstrained (it then couples to nothing in the calibration).
    double max_diag = 1.0;
    for (int k = 0; k < n_body; ++k) max_diag = std::max(max_diag, H_nn.coeff(k, k));
    Eigen::SparseMatrix<double> ridge(n_body, n_body);
    ridge.setIdentity();
    H_nn += 1e-12 * max_diag * ridge;
    const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(H_nn);
    return H_cc - H_nc.transpose() * ldlt.solve(H_nc);
  }

  // The analytic null directions of the motion classes of all data so far (within the trust
  // tolerances), from obscal::observability.
  // More data can only break a motion constraint, never restore one: once the motion is general,
  // it stays general and the classification (linear in the data) is not repeated.
  // The motion is classified on the estimated body poses (fused with the global sensor), not on the
  // raw odometry, whose drift alone could break a constraint such as a fixed rotation axis.
  std::vector<NullDirection> analyticNullDirections() {
    if (motion_is_general) return {};
    std::vector<MotionSample> motion_samples = marginalized_motion;
    for (const auto& kf : window) motion_samples.push_back({kf->t_k_ns, se3FromParameters(kf->pose.data()), kf->twist});
    const MotionClassification classes =
        classifyMotion(motion_samples, MotionTolerances{options.tolerances.rotation_rad, options.tolerances.translation_m});
    motion_is_general = classes.classes.size() == 1 && classes.classes.front() == MotionClass::kGeneral;
    return positionSensor() ? globalPositionNullDirections(motion_samples, classes, lever)
                            : globalPoseNullDirections(motion_samples, classes);
  }

  GateResult gate() {
    return applyObservabilityGate(calibrationInformation(), analyticNullDirections(), options.global_kind,
                                  options.tolerances);
  }

  // Solves, gates, and when the unobservable subspace changed, holds the new one at the prior and
  // solves again: unobservable directions never drift with the solver.
  GateResult solveGated() {
    solve(options.max_iterations);
    GateResult result = gate();
    if (!sameSubspace(result.held_directions, held)) {
      held = result.held_directions;
      held_scale = result.scale;
      solve(options.max_iterations);
      result = gate();
    }
    return result;
  }

  static bool sameSubspace(const std::vector<Eigen::VectorXd>& a, const std::vector<Eigen::VectorXd>& b) {
    if (a.size() != b.size()) return false;
    for (const Eigen::VectorXd& v : a) {
      double inside = 0.0;
      for (const Eigen::VectorXd& w : b) inside += std::pow(v.dot(w), 2);
      if (inside < 0.99) return false;
    }
    return true;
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
      CalibratorOptions used = options;
      used.odometry_translation_frame = translation_frame_free ? CalibratorOptions::TranslationFrame::kEstimated
                                                               : CalibratorOptions::TranslationFrame::kSameAsAttitude;
      checkSplitHalfConsistency(log, used, out);
      last_check = out;
      last_check_size = log.global.size();
      return;
    }
    out.consistency = last_check->consistency;
    for (ParameterReport& p : out.parameters) {
      for (const ParameterReport& q : last_check->parameters) {
        if (q.block == p.block && p.trusted && !q.trusted && q.halves_disagreement) {
          p.trusted = false;
          p.halves_disagreement = q.halves_disagreement;
        }
      }
    }
  }

  CalibrationEstimate estimate(ConsistencyRefresh refresh) {
    CalibrationEstimate out;
    out.sensor = options.global_kind;
    if (!initialised && !tryInitialise(true)) {
      out.status = status;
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
      result = solveGated();
    } catch (const NumericalFailure& e) {
      out.status = e.what();
      out.counts = counts;
      return out;
    }
    out.counts = counts;
    out.time_offset_search = time_offset_search;
    out.noise = noise;
    out.noise_estimated = noise_estimated;
    if (last_solve.failed) {
      out.status = last_solve.reason;
      return out;
    }
    out.valid = true;
    out.status = status;
    out.T_bc = positionSensor() ? SE3(SO3(), lever) : se3FromParameters(T_bc.data());
    out.tau_bc_s = tau[0];
    out.covariance = result.covariance;
    out.parameters = result.parameters;
    if (!last_solve.converged) {
      for (ParameterReport& p : out.parameters) {
        p.trusted = false;
        p.solver_issue = last_solve.reason;
      }
    }
    applyConsistencyCheck(out, refresh);
    return out;
  }

  // Common checks of a global measurement and its covariance (empty: none given); returns the
  // reason to reject it.
  std::optional<std::string> checkGlobal(Timestamp t_c_ns, const Eigen::MatrixXd& covariance) {
    if (t_c_ns <= last_global_ns) {
      ++counts.rejected_out_of_order;
      return "global stamp " + std::to_string(t_c_ns) + " ns is not after the previous one";
    }
    if (covariance.size() == 0) return std::nullopt;
    try {
      validateCovariance(covariance, "global measurement covariance");
    } catch (const InvalidArgument& e) {
      ++counts.rejected_bad_covariance;
      return std::string(e.what());
    }
    return std::nullopt;
  }

  CalibratorOptions options;
  MeasurementCounts counts;
  std::deque<StampedPose> local;
  std::deque<GlobalSample> pending;
  bool initialised = false;
  std::string status = "waiting for data";
  SE3 T_ao;
  double tau_ref = 0.0;
  std::array<double, 7> T_bc{};
  std::array<double, 7> prior_T_bc{};
  Eigen::Vector3d lever = Eigen::Vector3d::Zero();
  double tau[1] = {0.0};
  std::deque<std::unique_ptr<Keyframe>> window;
  std::vector<MotionSample> marginalized_motion;  // estimated pose and twist of every marginalised keyframe
  bool motion_is_general = false;
  std::optional<detail::Factor> prior;
  std::vector<Eigen::VectorXd> held;
  Eigen::VectorXd held_scale;
  std::shared_ptr<detail::CalibrationPinCost> pin;
  Timestamp last_global_ns = std::numeric_limits<Timestamp>::min();
  NoiseLevels noise;  // the levels in use: configured, then estimated at initialisation
  bool noise_estimated = false;
  Timestamp keyframe_spacing = 0;
  SolveOutcome last_solve;
  std::size_t next_initialisation_size = 0;
  std::optional<TimeOffsetEstimate> time_offset_search;  // of the initialisation, for the report
  MeasurementLog log;  // every accepted measurement, for the consistency check
  std::optional<CalibrationEstimate> last_check;
  std::size_t last_check_size = 0;
  // The odometry's translation frame against its attitude (RelativePoseInFrameCost), estimated
  // when the initial data show the two disagree.
  bool translation_frame_free = false;
  double translation_frame[3] = {0.0, 0.0, 0.0};
};

Calibrator::Calibrator(const CalibratorOptions& options) : impl_(nullptr) {
  validateOptions(options);
  impl_ = std::make_unique<Impl>(options);
  impl_->log.position_sensor = options.global_kind == GlobalSensorKind::kPosition;
}

Calibrator::~Calibrator() = default;

MeasurementStatus Calibrator::addLocalPose(Timestamp t_ns, const SE3& T_ob) {
  Impl& s = *impl_;
  if (!T_ob.translation().allFinite() || !T_ob.rotation().matrix().allFinite()) {
    ++s.counts.rejected_non_finite;
    return {false, "local pose is not finite"};
  }
  if (!s.local.empty() && t_ns <= s.local.back().t_ns) {
    ++s.counts.rejected_out_of_order;
    return {false, "local pose stamp " + std::to_string(t_ns) + " ns is not after the previous one"};
  }
  s.local.push_back({t_ns, T_ob});
  if (s.options.consistency_check) s.log.local.push_back({t_ns, T_ob});
  ++s.counts.local_accepted;
  if (s.initialised) s.processPending(false);
  return {true, {}};
}

MeasurementStatus Calibrator::addGlobalPose(Timestamp t_c_ns, const SE3& T_ac, const Matrix6d* covariance) {
  Impl& s = *impl_;
  if (s.positionSensor()) throw InvalidArgument("Calibrator: configured for a global position sensor, got a pose");
  if (!T_ac.translation().allFinite() || !T_ac.rotation().matrix().allFinite()) {
    ++s.counts.rejected_non_finite;
    return {false, "global pose is not finite"};
  }
  const Eigen::MatrixXd given = covariance ? Eigen::MatrixXd(*covariance) : Eigen::MatrixXd();
  if (auto why = s.checkGlobal(t_c_ns, given)) return {false, *why};
  s.last_global_ns = t_c_ns;
  s.pending.push_back({t_c_ns, T_ac, Eigen::Vector3d::Zero(), given});
  if (s.options.consistency_check) s.log.global.push_back({t_c_ns, T_ac, Eigen::Vector3d::Zero(), given});
  ++s.counts.global_accepted;
  if (!s.initialised) s.tryInitialise(false);
  if (s.initialised) s.processPending(false);
  return {true, {}};
}

MeasurementStatus Calibrator::addGlobalPosition(Timestamp t_c_ns, const Eigen::Vector3d& r_ca_a,
                                                const Eigen::Matrix3d* covariance) {
  Impl& s = *impl_;
  if (!s.positionSensor()) throw InvalidArgument("Calibrator: configured for a global pose sensor, got a position");
  if (!r_ca_a.allFinite()) {
    ++s.counts.rejected_non_finite;
    return {false, "global position is not finite"};
  }
  const Eigen::MatrixXd given = covariance ? Eigen::MatrixXd(*covariance) : Eigen::MatrixXd();
  if (auto why = s.checkGlobal(t_c_ns, given)) return {false, *why};
  s.last_global_ns = t_c_ns;
  s.pending.push_back({t_c_ns, SE3(), r_ca_a, given});
  if (s.options.consistency_check) s.log.global.push_back({t_c_ns, SE3(), r_ca_a, given});
  ++s.counts.global_accepted;
  if (!s.initialised) s.tryInitialise(false);
  if (s.initialised) s.processPending(false);
  return {true, {}};
}

CalibrationEstimate Calibrator::estimate(ConsistencyRefresh refresh) { return impl_->estimate(refresh); }
const MeasurementCounts& Calibrator::counts() const { return impl_->counts; }
bool Calibrator::initialised() const { return impl_->initialised; }
const CalibratorOptions& Calibrator::options() const { return impl_->options; }

}  // namespace obscal
