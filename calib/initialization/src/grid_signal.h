// A signal on a uniform grid with missing samples, and the operations the lag search needs on it
// (used by lag_search.cpp and time_offset.cpp; see time_offset.h for the method).
//
// Contract
//   GridSignal holds values[k] at grid index first + k (spacing and origin known to the caller); NaN
//   marks a missing sample (its window touched a gap).
//   decimate(s): the signal at half the rate, sample m the average of samples 2m and 2m + 1 of s
//     (missing if either is), so that a lag L of the result is lag 2L of s.
//   centred(s): s minus the mean of its present samples (missing samples stay missing).
//   smoothedStd(v, window): the standard deviation of the moving average over `window` samples,
//     windows with a missing sample skipped; 0 when fewer than two windows remain.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace obscal::detail {

struct GridSignal {
  std::int64_t first = 0;
  std::vector<double> values;
};

GridSignal decimate(const GridSignal& s);
GridSignal centred(GridSignal s);
double smoothedStd(const std::vector<double>& v, std::size_t window);

}  // namespace obscal::detail
