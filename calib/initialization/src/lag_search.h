// Coarse-to-fine search for the integer-grid lag best aligning two uniformly sampled signals with
// missing samples (used by time_offset.cpp and off_grid_refinement.cpp; see time_offset.h for the
// method and the rules). The correlation and evidence per lag are grid_correlation.h's.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "grid_signal.h"
#include "obscal/initialization/time_offset.h"

namespace obscal::detail {

struct LagSearchSettings {
  double spacing_s = 0.0;       // finest grid spacing h0
  std::int64_t max_lag = 0;     // lags 0..max_lag at the finest level
  std::size_t max_coarse_lags = 0;
  double min_overlap_s = 0.0;   // per lag, counting pairs present in both signals
  double min_correlation = 0.0;
  double min_peak_margin = 0.0;
};

// A lag with its correlation; lag in finest-grid samples (a coarse lag L of level l is L 2^l).
struct LagPoint {
  double lag = 0.0;
  double ncc = 0.0;
  double overlap_s = 0.0;
};

enum class LagBound { kNone, kFirst, kLast };

struct LagSearchResult {
  TimeOffsetRefusal refusal = TimeOffsetRefusal::kNone;
  std::string reason;                 // refusal; lag values in the text are in seconds relative to lag 0
  std::optional<LagPoint> peak;       // refined, sub-sample lag (set unless no lag had enough overlap)
  std::optional<LagPoint> runner_up;  // strongest separate coarse peak
  LagBound bound = LagBound::kNone;   // the peak is at lag 0 or max_lag
  std::vector<LagPoint> coarse_curve;  // lags with enough overlap, increasing
  double coarse_spacing_s = 0.0;
};

// NCC of x and y at one lag (x[i] with y[i - lag]) over the pairs present in both, with their
// overlap in seconds; nullopt if the overlap is shorter than min_overlap_s or a signal is constant.
std::optional<LagPoint> correlationAt(const GridSignal& x, const GridSignal& y, std::int64_t lag, double spacing_s,
                                      double min_overlap_s);

// x[i] is paired with y[j] at lag L when i = j + L.
LagSearchResult searchLag(const GridSignal& x, const GridSignal& y, const LagSearchSettings& settings);

}  // namespace obscal::detail
