// Coarse-to-fine search for the integer-grid lag maximising the normalised cross-correlation of two
// uniformly sampled signals (used by time_offset.cpp; see time_offset.h for the method).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace obscal::detail {

// Samples values[k] at grid index first + k (spacing and origin known to the caller).
struct GridSignal {
  std::int64_t first = 0;
  std::vector<double> values;
};

struct LagSearchSettings {
  double spacing_s = 0.0;       // finest grid spacing h0
  std::int64_t max_lag = 0;     // lags 0..max_lag at the finest level
  std::size_t max_coarse_lags = 0;
  double min_overlap_s = 0.0;   // per lag
  double min_correlation = 0.0;
  double min_peak_margin = 0.0;
};

struct LagSearchResult {
  bool ok = false;
  double lag = 0.0;  // in finest-grid samples, sub-sample by parabolic interpolation
  double correlation = 0.0;
  std::string reason;  // refusal; lag values in the text are in seconds relative to lag 0
};

// x[i] is paired with y[j] at lag L when i = j + L.
LagSearchResult searchLag(const GridSignal& x, const GridSignal& y, const LagSearchSettings& settings);

}  // namespace obscal::detail
