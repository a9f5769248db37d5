// Initial time offset tau_bc between a local odometry stream and a global stream, by
// cross-correlating signals that do not depend on the unknown extrinsic or world frames.
//
// Convention (docs/conventions.md): t_b = t_c + tau_bc for the same physical instant. The estimate
// is the tau_bc that maximises the normalised cross-correlation (NCC) of s_b(t + tau) with s_c(t),
// where s is the angular-rate magnitude |omega| (pose vs pose) or the speed |v| (pose vs position).
//
// Method
//   Both signals are resampled, through Trajectory's interpolation, on grids of the spacing
//   resolution (TimeOffsetSearch::resolution_s, or by default the shorter median sample period of
//   the two streams), the body grid shifted by min_s so that every candidate tau on the grid
//   tau = min_s + k h is an integer lag. A pyramid halves the sample rate per level by averaging
//   pairs (a low-pass, so coarse levels do not alias). The coarsest level whose lag count is at
//   most max_coarse_lags is searched exhaustively over [min_s, max_s]; each finer level searches
//   only +-3 lags around the doubled peak of the level above; at the finest level a parabola
//   through the peak and its neighbours gives the sub-sample offset. A +-300 s search therefore
//   costs a few milliseconds instead of a full-resolution sweep.
//   The NCC at each lag uses only the part of the streams that overlaps at that lag, so streams
//   that overlap only partly are fine; a lag counts only if its overlap is at least
//   max(min_overlap_s, min_overlap_fraction * span of the shorter stream).
//
// Refusals (ok = false; reason names the quantity, its value and the threshold):
//   "signal too flat: std of |omega_b| (...) is X < min_signal_std": constant-rate rotation, no
//      rotation (or constant speed / standing still for speeds). The std is taken after a moving
//      average over flatness_window_s, so sensor noise alone does not count as excitation.
//   "overlap too short: ...": no tau in [min_s, max_s] makes the streams overlap long enough.
//   "peak at the edge of the search range ...": the true offset is probably outside [min_s, max_s].
//   "peak ambiguous: ...": at the coarse level, a lag outside the best peak's region (the lags around
//      it whose NCC stays above best - min_peak_margin) also comes above best - min_peak_margin, so a
//      separate peak rivals the best (periodic motion, e.g. a pure sinusoid or a repeated figure,
//      fixes tau only modulo the period).
//   "correlation too low: ...": the best NCC is below min_correlation (unrelated streams, wrong data).
// Weak cases (ok = true but the estimate is less precise): slowly varying signals (the correlation
//   peak is broad), speeds when the lever arm is long and the rotation fast (|v_c| = |v_b + C_ob
//   (omega x r_cb_b)| differs from |v_b| by |omega| |r_cb_b|), low-rate global streams.
//
// Errors: throws InvalidArgument for min_s >= max_s, non-finite bounds or thresholds, a negative
//   resolution, an empty position list; Trajectory's own InvalidArgument for positions whose stamps
//   do not strictly increase.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "obscal/core/trajectory.h"

namespace obscal {

struct TimeOffsetSearch {
  double min_s = -5.0, max_s = 5.0;  // search range for tau_bc (t_b = t_c + tau_bc)
  // Grid spacing of the finest level; 0 selects the shorter median sample period of the streams.
  double resolution_s = 0.0;
  // The coarsest level searched exhaustively has at most this many lags (coarse-to-fine).
  std::size_t max_coarse_lags = 2048;
  double min_overlap_s = 5.0;
  double min_overlap_fraction = 0.5;  // of the shorter stream's span; short overlaps correlate by chance
  double min_signal_std = 0.05;       // rad/s for rates, m/s for speeds
  double flatness_window_s = 0.2;     // moving average before the flatness test
  double min_correlation = 0.3;
  double min_peak_margin = 0.1;       // best NCC minus the best separate peak
};

struct TimeOffsetEstimate {
  bool ok = false;            // false: refused (signal too flat, overlap too short, peak ambiguous)
  double tau_bc_s = 0.0;
  double correlation = 0.0;   // normalised cross-correlation at the peak
  double resolution_s = 0.0;  // grid spacing of the final refinement
  std::string reason;         // why it was refused, or a one-line summary
};

// Pose vs pose: correlates |omega_b(t_b)| of local_T_ob with |omega_c(t_c)| of global_T_ac. The rate
// magnitude is invariant to the extrinsic rotation and to both world frames.
TimeOffsetEstimate estimateTimeOffsetFromRotationRates(const Trajectory& local_T_ob, const Trajectory& global_T_ac,
                                                       const TimeOffsetSearch& search);

// Pose vs position (GPS): correlates the speed |v_bo_o| of local_T_ob with the speed of the
// positions r_ca_a (differentiated through a position-only Trajectory). Needs at least 2 positions.
TimeOffsetEstimate estimateTimeOffsetFromSpeeds(const Trajectory& local_T_ob,
                                                const std::vector<StampedPosition>& global_r_ca_a,
                                                const TimeOffsetSearch& search);

}  // namespace obscal
