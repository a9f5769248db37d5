#include "grid_signal.h"

#include <algorithm>
#include <cmath>

namespace obscal::detail {
namespace {

std::int64_t floorDiv2(std::int64_t v) { return v >= 0 ? v / 2 : -((-v + 1) / 2); }

}  // namespace

// Both grids shift by half a fine step, so lags keep their meaning: a lag L here is lag 2L below.
GridSignal decimate(const GridSignal& s) {
  GridSignal out;
  const std::int64_t begin = s.first;
  const std::int64_t end = s.first + static_cast<std::int64_t>(s.values.size());
  out.first = floorDiv2(begin + 1);
  for (std::int64_t m = out.first; 2 * m + 1 < end; ++m) {
    out.values.push_back(0.5 * (s.values[static_cast<std::size_t>(2 * m - begin)] +
                                s.values[static_cast<std::size_t>(2 * m + 1 - begin)]));
  }
  return out;
}

// Removing the mean keeps the running sums of squares of the correlation from losing precision.
GridSignal centred(GridSignal s) {
  double sum = 0.0;
  std::size_t count = 0;
  for (double v : s.values) {
    if (!std::isnan(v)) {
      sum += v;
      ++count;
    }
  }
  const double mean = count > 0 ? sum / static_cast<double>(count) : 0.0;
  for (double& v : s.values) v -= mean;
  return s;
}

// The moving average keeps white sensor noise from passing for excitation.
double smoothedStd(const std::vector<double>& v, std::size_t window) {
  window = std::max<std::size_t>(1, std::min(window, v.size()));
  std::vector<double> prefix(v.size() + 1, 0.0);
  std::vector<std::size_t> present(v.size() + 1, 0);
  for (std::size_t k = 0; k < v.size(); ++k) {
    const bool ok = !std::isnan(v[k]);
    prefix[k + 1] = prefix[k] + (ok ? v[k] : 0.0);
    present[k + 1] = present[k] + (ok ? 1 : 0);
  }
  std::vector<double> smooth;
  for (std::size_t k = 0; k + window <= v.size(); ++k) {
    if (present[k + window] - present[k] == window) {
      smooth.push_back((prefix[k + window] - prefix[k]) / static_cast<double>(window));
    }
  }
  if (smooth.size() < 2) return 0.0;
  double mean = 0.0, sq = 0.0;
  for (double s : smooth) mean += s;
  mean /= static_cast<double>(smooth.size());
  for (double s : smooth) sq += (s - mean) * (s - mean);
  return std::sqrt(sq / static_cast<double>(smooth.size()));
}

}  // namespace obscal::detail
