#include "signal_stream.h"

#include <algorithm>
#include <cstddef>
#include <limits>
#include <utility>

#include "time_arithmetic.h"

namespace obscal::detail {
namespace {

// Splits the stamps at gaps (steps longer than max_gap_s) and keeps the runs at least window_s long.
std::vector<Run> gapFreeRuns(const std::vector<Timestamp>& stamps, double max_gap_s, double window_s) {
  std::vector<Run> runs;
  std::size_t first = 0;
  for (std::size_t k = 1; k <= stamps.size(); ++k) {
    if (k < stamps.size() && secondsBetween(stamps[k], stamps[k - 1]) <= max_gap_s) continue;
    if (secondsBetween(stamps[k - 1], stamps[first]) >= window_s) runs.push_back({stamps[first], stamps[k - 1]});
    first = k;
  }
  return runs;
}

}  // namespace

double medianPeriod(const std::vector<Timestamp>& stamps) {
  std::vector<double> periods;
  for (std::size_t k = 1; k < stamps.size(); ++k) periods.push_back(secondsBetween(stamps[k], stamps[k - 1]));
  std::nth_element(periods.begin(), periods.begin() + static_cast<std::ptrdiff_t>(periods.size() / 2), periods.end());
  return periods[periods.size() / 2];
}

std::vector<Timestamp> stampsOf(const Trajectory& trajectory) {
  std::vector<Timestamp> stamps;
  for (const StampedPose& p : trajectory.poses()) stamps.push_back(p.t_ns);
  return stamps;
}

double signalWindow(const TimeOffsetSearch& search, double period_b, double period_c) {
  return std::max(search.rate_window_s, 2.0 * std::max(period_b, period_c));
}

SignalStream makeSignalStream(const char* name, const std::vector<Timestamp>& stamps, double median_period_s,
                              double window_s, WindowedSignal value) {
  SignalStream s{name, median_period_s, {}, 0, 0, std::move(value)};
  s.runs = gapFreeRuns(stamps, kGapPeriods * s.median_period_s, window_s);
  if (!s.runs.empty()) {
    s.usable_begin_ns = addSeconds(s.runs.front().begin, 0.5 * window_s);
    s.usable_end_ns = addSeconds(s.runs.back().end, -0.5 * window_s);
  }
  return s;
}

GridSignal sampleSignal(const SignalStream& stream, Timestamp origin_ns, double offset_s, double h, std::int64_t first,
                        std::int64_t last, double window_s) {
  GridSignal g;
  g.first = first;
  g.values.reserve(static_cast<std::size_t>(std::max<std::int64_t>(0, last - first + 1)));
  std::size_t run = 0;
  for (std::int64_t i = first; i <= last; ++i) {
    const Timestamp t = addSeconds(origin_ns, offset_s + static_cast<double>(i) * h);
    const Timestamp from = addSeconds(t, -0.5 * window_s), to = addSeconds(t, 0.5 * window_s);
    while (run < stream.runs.size() && stream.runs[run].end < to) ++run;
    const bool inside = run < stream.runs.size() && stream.runs[run].begin <= from;
    g.values.push_back(inside ? stream.value(from, to) : std::numeric_limits<double>::quiet_NaN());
  }
  return g;
}

}  // namespace obscal::detail
