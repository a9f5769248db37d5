#include "initialiser.h"

#include <algorithm>
#include <limits>
#include <sstream>

#include "whole_recording_model.h"

namespace obscal::detail {
namespace {

// Refusals that more data can lift wait for a quarter more. The evidence test counts one
// independent sample per correlation time of the signals, which for smooth motion is several
// seconds and grows with the data: past kWeakEvidenceOverlaps times the initialisation duration, a
// unique peak of correlation at least kWeakEvidenceMinCorrelation is taken and the solve refines it.
constexpr double kWeakEvidenceOverlaps = 1.5;
constexpr double kWeakEvidenceMinCorrelation = 0.9;

Timestamp medianSpacing(std::vector<Timestamp> stamps) {
  if (stamps.size() < 2) return 0;
  std::vector<Timestamp> periods;
  for (std::size_t k = 1; k < stamps.size(); ++k) periods.push_back(stamps[k] - stamps[k - 1]);
  std::nth_element(periods.begin(), periods.begin() + static_cast<std::ptrdiff_t>(periods.size() / 2), periods.end());
  return periods[periods.size() / 2];
}

}  // namespace

std::optional<InitialState> Initialiser::tryInitialise(const LocalStream& local, const GlobalMeasurements& globals,
                                                       const NoiseLevels& configured, bool force) {
  if (local.size() < 2 || globals.size() < 2) {
    status_ = "waiting for data: need local and global measurements";
    return std::nullopt;
  }
  if (!readyToTry(local.frontTime(), local.backTime(), globals, force)) return std::nullopt;
  const Trajectory local_traj = local.trajectory();
  std::ostringstream notes;
  const std::optional<double> tau = initialTimeOffset(local_traj, globals, force, true, notes);
  if (!tau) return std::nullopt;
  InitialState state;
  state.tau_bc_s = *tau;
  const WorldAlignment alignment = model_.initialise(local_traj, globals, state.tau_bc_s, notes);
  if (!alignment.ok) {
    refuse(alignment.reason + " (" + notes.str() + ")", globals.size());
    return std::nullopt;
  }
  state.T_ao = alignment.T_ao;
  state.translation_frame_free = alignment.translation_frame_free;
  *model_.timeOffset() = state.tau_bc_s;
  state.keyframe_spacing = keyframeSpacing(local.stamps(), globals, 0);
  state.noise = configured;
  if (options_.estimate_noise_from_data) notes << "; " << estimateNoise(local, globals, state);
  state.note = notes.str();
  status_ = "initialised (" + state.note + ")";
  return state;
}

bool Initialiser::readyToTry(Timestamp body_front, Timestamp body_back, const GlobalMeasurements& globals,
                             bool force) {
  if (force) return true;
  const double overlap_s = bestShiftOverlap(body_front, body_back, globals);
  if (overlap_s < options_.initialisation_duration_s) {
    status_ = "waiting for data: " + std::to_string(overlap_s) +
              " s of data overlap at the best time offset in the search range so far";
    return false;
  }
  // A refused attempt is retried once the global data have grown by a quarter (an attempt costs
  // up to a few hundred ms and grows with the data), until estimate() forces the initialisation.
  return globals.size() >= next_attempt_size_;
}

void Initialiser::refuse(const std::string& reason, std::size_t global_count) {
  status_ = "initialisation refused: " + reason;
  next_attempt_size_ = global_count + global_count / 4;
}

std::optional<double> Initialiser::initialTimeOffset(const Trajectory& body, const GlobalMeasurements& globals,
                                                     bool force, bool search, std::ostream& notes) {
  const double overlap_s = bestShiftOverlap(body.startTime(), body.endTime(), globals);
  if (!options_.initialise_from_data || !search) return options_.prior_tau_bc_s;
  const TimeOffsetEstimate t = model_.searchTimeOffset(body, globals);
  time_offset_search_ = t;
  if (!force && mayResolveWithMoreData(t, overlap_s, globals.size())) return std::nullopt;
  return initialOffset(t, overlap_s, notes);
}

Timestamp Initialiser::keyframeSpacing(const std::vector<Timestamp>& body_stamps, const GlobalMeasurements& globals,
                                       Timestamp minimum) const {
  if (options_.min_keyframe_spacing_s > 0.0) return fromSeconds(options_.min_keyframe_spacing_s);
  std::vector<Timestamp> global_stamps;
  for (const GlobalMeasurement& m : globals) global_stamps.push_back(m.t_c_ns);
  return std::max({medianSpacing(body_stamps), medianSpacing(global_stamps), minimum});
}

// The longest overlap of the two buffered spans over time offsets in the search range: the overlap
// is piecewise linear in tau, so its maximum lies at a range bound or where an end of one span
// meets the same end of the other.
double Initialiser::bestShiftOverlap(Timestamp body_front, Timestamp body_back, const GlobalMeasurements& globals) const {
  const double l0 = toSeconds(body_front), l1 = toSeconds(body_back);
  const double g0 = toSeconds(globals.front().t_c_ns), g1 = toSeconds(globals.back().t_c_ns);
  const double lo = options_.time_offset_search_min_s, hi = options_.time_offset_search_max_s;
  double best = -std::numeric_limits<double>::infinity();
  for (double shift : {lo, hi, l0 - g0, l1 - g1}) {
    shift = std::clamp(shift, lo, hi);
    best = std::max(best, std::min(l1, g1 + shift) - std::max(l0, g0 + shift));
  }
  return best;
}

bool Initialiser::mayResolveWithMoreData(const TimeOffsetEstimate& t, double overlap_s, std::size_t global_count) {
  const bool waitable = t.refusal == TimeOffsetRefusal::kOverlapTooShort ||
                        (t.refusal == TimeOffsetRefusal::kEvidenceTooWeak && !acceptWeakEvidence(t, overlap_s)) ||
                        t.refusal == TimeOffsetRefusal::kPeakAmbiguous;
  if (!waitable) return false;
  next_attempt_size_ = global_count + global_count / 4;
  status_ = "waiting for data: the time-offset search needs more (" + t.reason + ")";
  return true;
}

bool Initialiser::acceptWeakEvidence(const TimeOffsetEstimate& t, double overlap_s) const {
  return t.refusal == TimeOffsetRefusal::kEvidenceTooWeak && t.peak && t.peak->ncc >= kWeakEvidenceMinCorrelation &&
         overlap_s >= kWeakEvidenceOverlaps * options_.initialisation_duration_s;
}

// The initial offset from a search: its estimate, a weak but unique peak (see above), or the prior.
double Initialiser::initialOffset(const TimeOffsetEstimate& t, double overlap_s, std::ostream& notes) const {
  const char* signal = model_.signalName();
  if (t.ok) {
    notes << "time offset: from " << signal << " correlation";
    return t.tau_bc_s;
  }
  if (acceptWeakEvidence(t, overlap_s)) {
    notes << "time offset: from " << signal << " correlation, weak evidence (" << t.reason << ")";
    return std::clamp(t.peak->tau_bc_s, options_.time_offset_search_min_s, options_.time_offset_search_max_s);
  }
  notes << "time offset: prior (" << t.reason << ")";
  return options_.prior_tau_bc_s;
}

// Replaces the configured noise levels by those of the buffered data (noise_levels.h), on the
// keyframes the buffer will give, at the initial extrinsic and time offset. Returns a note.
std::string Initialiser::estimateNoise(const LocalStream& local, const GlobalMeasurements& globals,
                                       InitialState& state) const {
  const std::vector<NoiseSample> samples = keyframeNoiseSamples(local, globals, state.tau_bc_s, state.keyframe_spacing);
  if (samples.size() < kMinimumNoiseSamples) {
    return "noise levels: as configured (" + std::to_string(samples.size()) + " samples are too few to estimate them)";
  }
  // The buffer's seconds cannot place a fixed point of the global world (D117): on fr1/xyz's first
  // 10 s the fit took one 0.75 m from the start, and the rotation moved by 0.4 deg; the whole
  // recording decides that.
  NoiseFitOptions fit;
  fit.fixed_point = false;
  state.noise = model_.estimateNoise(samples, state.T_ao, state.noise, fit);
  state.noise_estimated = true;
  return "noise levels from the data: " + noiseLevelsText(state.noise);
}

}  // namespace obscal::detail
