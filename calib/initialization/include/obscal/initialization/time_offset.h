// Initial time offset tau_bc between a local odometry stream and a global stream, by
// cross-correlating signals that do not depend on the unknown extrinsic or world frames.
//
// Convention (docs/conventions.md): t_b = t_c + tau_bc for the same physical instant. The estimate
// is the tau_bc in [min_s, max_s] that best aligns s_b(t + tau) with s_c(t), where s is the angular
// rate magnitude (pose vs pose) or the speed (pose vs position), each taken over a window:
// |Log(C(t - w/2)^T C(t + w/2))| / w, or |r(t + w/2) - r(t - w/2)| / w, with w = rate_window_s (at
// least two sample periods of the slower stream). The window is a zero-phase low-pass: it does not
// shift the peak, and it averages the pose noise that a rate between neighbouring samples would
// amplify by the sample rate. Both quantities are invariant to the extrinsic and to the world frames.
//
// Irregular stamps (docs/time_offset_initialisation.md)
//   A gap is a step between consecutive stamps longer than kGapPeriods median sample periods of
//   that stream. A signal sample whose window touches a gap is missing, not interpolated across the
//   gap (an interpolated ramp there is not the motion and biased the peak by several ms): each
//   candidate shift correlates only the pairs of samples present in both streams. A stamp that is
//   separated from the rest by gaps on both sides and covers less than one window (a stray stamp,
//   e.g. one line stamped 1.0 s among stamps at 1.7e9 s) is not part of the usable span, so it
//   neither widens the grids nor the search. Positions and poses must have strictly increasing
//   stamps (Trajectory's rule): a caller with duplicated stamps keeps the first sample of each stamp.
//
// Method
//   The search range, widened by a guard band beyond each bound (kBoundGuardMin_s), is first cut
//   to the shifts at which the usable spans overlap by at least min_overlap_s, and the grids cover only the part of each stream that such a shift can pair with
//   the other: their size follows the usable overlap, not the streams' spans. If a grid would still
//   exceed kMaxGridSamples the search is refused (kSearchTooLarge) instead of allocating it.
//   Grid spacing h = resolution_s (default: the shorter median sample period); the body grid is
//   shifted so that every candidate tau = lo + k h is an integer lag. A pyramid halves the rate per
//   level by averaging pairs (a sample is missing if either parent is). The coarsest level with at
//   most max_coarse_lags lags is searched exhaustively; each finer level searches +-3 lags around
//   the doubled peak; at the finest level a parabola through the peak and its neighbours gives a
//   sub-sample offset, which is then refined off the grid (the body signal resampled at the exact
//   shifted times, steps h/2 ... h/128, a final parabola): a 3-point parabola on grid lags alone is
//   biased by a few % of h where the peak is not a parabola (0.8 ms at 33 Hz).
//   At every lag the normalised cross-correlation (NCC, Pearson) is computed over the pairs present
//   at that lag only, with that overlap's own means and variances. Shifts with short overlaps give
//   high NCC by chance, so the peak is chosen by the evidence z = atanh(NCC) sqrt(overlap_s) (Fisher's
//   z, proportional to the significance of the correlation over the overlap) rather than by the NCC
//   alone: a chance 0.8 over 5 s does not beat 0.99 over 60 s, and no fixed fraction of a stream's
//   span is required, so a true shift with a partial overlap is not excluded. At equal overlap
//   the choice and the ambiguity test below reduce to plain NCC comparisons.
//
// Refusals (ok = false, refusal says which, reason names the quantity, its value and the threshold):
//   kSignalTooFlat "signal too flat: std of |omega_b| (...) is X < min_signal_std": constant-rate
//      rotation, no rotation (or constant speed / standing still for speeds). The std is taken after
//      a moving average over flatness_window_s, so sensor noise alone does not count as excitation.
//   kOverlapTooShort "overlap too short: ...": no tau in [min_s, max_s] makes the usable spans
//      overlap by min_overlap_s. A streaming caller should wait for more data, not fall back to a
//      prior outside the range.
//   kCorrelationTooLow "correlation too low: ...": the best NCC is below min_correlation.
//   kPeakAmbiguous "peak ambiguous: ...": at the coarse level, a separate peak (outside the best
//      peak's lobe) rivals the best: its evidence comes above that of NCC best - min_peak_margin at
//      the best's overlap, or its overlap is at least half the best's and its NCC comes within
//      min_peak_margin of the best (periodic motion fixes tau only modulo the period). A separate
//      peak over a much shorter overlap counts by its evidence only: its NCC is mostly chance.
//   kPeakAtBound "peak at the edge of the search range ...": the correlation is highest beyond a
//      bound (in the guard band, see kBoundGuardMin_s) or at an edge of the searched shifts, so the
//      true offset probably lies outside [min_s, max_s]. tau_bc_s is then held at the nearest point
//      of [min_s, max_s], peak says where the correlation is highest, and peak_bound says which user
//      bound it lies beyond (kNone: the edge came from the overlap limit inside the range).
//   kEvidenceTooWeak "evidence too weak: ...": the peak's significance atanh(NCC) sqrt(n - 3), with
//      n = overlap / (the signals' independence time, from their autocorrelation, Bartlett), is
//      less than 2 above sqrt(2 ln(range / independence time)), the largest significance chance
//      reaches over the independent shifts of the range. Typical of a streaming caller with only
//      seconds of overlap at any shift (a chance 0.53 over 6 s): wait for more data.
//   kSearchTooLarge "search too large: ...": a grid would exceed kMaxGridSamples.
// Weak cases (ok = true but the estimate is less precise): slowly varying signals (the correlation
//   peak is broad), speeds when the lever arm is long and the rotation fast (|v_c| = |v_b + C_ob
//   (omega x r_cb_b)| differs from |v_b| by |omega| |r_cb_b|), low-rate global streams.
//
// Guarantee: when ok or kPeakAtBound, tau_bc_s lies in [min_s, max_s]; the other refusals leave it
//   0, which is no value (a caller must use neither it nor a prior outside the range as the
//   offset). Stamps anywhere in the int64 range and any finite bounds are handled without integer
//   overflow.
//
// Errors: throws InvalidArgument for non-finite bounds (e.g. -inf..inf: give the range you mean),
//   min_s >= max_s, non-finite or out-of-range thresholds, a negative resolution, fewer than 2
//   positions; Trajectory's own InvalidArgument for positions whose stamps do not strictly increase.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "obscal/core/trajectory.h"

namespace obscal {

struct TimeOffsetSearch {
  double min_s = -5.0, max_s = 5.0;  // search range for tau_bc (t_b = t_c + tau_bc), finite
  // Grid spacing of the finest level; 0 selects the shorter median sample period of the streams.
  double resolution_s = 0.0;
  // The coarsest level searched exhaustively has at most this many lags (coarse-to-fine).
  std::size_t max_coarse_lags = 2048;
  double min_overlap_s = 5.0;      // per candidate shift, counting only samples present in both streams
  double rate_window_s = 0.2;      // window of the rate/speed signal (raised to 2 sample periods)
  double min_signal_std = 0.05;    // rad/s for rates, m/s for speeds
  double flatness_window_s = 0.2;  // moving average before the flatness test
  double min_correlation = 0.3;
  double min_peak_margin = 0.1;    // best NCC minus the best separate peak (at equal overlap)
};

// A step between consecutive stamps longer than this many median sample periods is a gap.
constexpr double kGapPeriods = 5.0;
// The shifts searched extend beyond each user bound by max(kBoundGuardMin_s, kBoundGuardFraction
// of the range width): a correlation peak there is reported as a peak at that bound, not replaced
// by the best side lobe inside the range.
constexpr double kBoundGuardMin_s = 2.0;
constexpr double kBoundGuardFraction = 0.1;
// Largest grid (samples per stream at the finest level) the search allocates: 4 Mi doubles, 32 MiB,
// e.g. 9.7 h at 120 Hz of usable overlap.
constexpr std::size_t kMaxGridSamples = std::size_t{1} << 22;

enum class TimeOffsetRefusal {
  kNone,  // ok
  kSignalTooFlat,
  kOverlapTooShort,
  kCorrelationTooLow,
  kPeakAmbiguous,
  kPeakAtBound,
  kEvidenceTooWeak,
  kSearchTooLarge,
};

enum class SearchBound { kNone, kLower, kUpper };

// One candidate shift of the correlation curve.
struct CorrelationPoint {
  double tau_bc_s = 0.0;
  double ncc = 0.0;        // normalised cross-correlation over the overlap at this shift
  double overlap_s = 0.0;  // seconds of samples present in both streams at this shift
};

struct TimeOffsetEstimate {
  bool ok = false;  // false: refused, see refusal and reason
  TimeOffsetRefusal refusal = TimeOffsetRefusal::kNone;
  double tau_bc_s = 0.0;      // in [min_s, max_s] when ok or kPeakAtBound; 0 otherwise
  double correlation = 0.0;   // NCC at the peak (finest level)
  double resolution_s = 0.0;  // grid spacing of the final refinement
  std::string reason;         // why it was refused, or a one-line summary

  // For reports (plots of the searched correlation). Filled whenever the search ran, including
  // the refusals kCorrelationTooLow, kPeakAmbiguous and kPeakAtBound.
  // The exhaustively searched coarse level, in increasing tau, spaced coarse_resolution_s: every
  // shift with at least min_overlap_s of overlap (shifts with less are left out). It spans the
  // guard band too, so it may extend up to max(kBoundGuardMin_s, kBoundGuardFraction (max_s -
  // min_s)) beyond each bound: a plot shows whether the correlation still rises beyond a bound.
  std::vector<CorrelationPoint> coarse_curve;
  double coarse_resolution_s = 0.0;
  // Where the correlation is highest: the refined tau (ok), or the coarse/grid peak (refusals); it
  // lies outside [min_s, max_s] only with kPeakAtBound, while tau_bc_s never does.
  std::optional<CorrelationPoint> peak;
  std::optional<CorrelationPoint> runner_up;  // the strongest separate coarse peak (by evidence), if any
  // Which user bound the peak lies beyond (kPeakAtBound), else kNone.
  SearchBound peak_bound = SearchBound::kNone;
};

// Pose vs pose: correlates the windowed rate magnitude |omega_b| of local_T_ob with |omega_c| of
// global_T_ac. The rate magnitude is invariant to the extrinsic rotation and to both world frames.
TimeOffsetEstimate estimateTimeOffsetFromRotationRates(const Trajectory& local_T_ob, const Trajectory& global_T_ac,
                                                       const TimeOffsetSearch& search);

// Pose vs position (GPS): correlates the windowed speed |v_bo_o| of local_T_ob with the speed of
// the positions r_ca_a. Needs at least 2 positions.
TimeOffsetEstimate estimateTimeOffsetFromSpeeds(const Trajectory& local_T_ob,
                                                const std::vector<StampedPosition>& global_r_ca_a,
                                                const TimeOffsetSearch& search);

}  // namespace obscal
