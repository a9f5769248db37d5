// One stream's windowed signal for the time-offset search (used by time_offset.cpp and
// off_grid_refinement.cpp; see time_offset.h, "Irregular stamps", for the rules).
//
// Contract
//   makeSignalStream(name, stamps, period, window_s, value): the stream's gap-free runs (split where
//     a step exceeds kGapPeriods x period, kept if at least window_s long, in time order) and its
//     usable span [first run's begin + w/2, last run's end - w/2] (0, 0 when no run is kept).
//     `value(from, to)` is the signal over a window, called only with both ends inside one run.
//   sampleSignal(stream, origin, offset_s, h, first, last, window_s): the signal at
//     origin + offset_s + i h for i in [first, last] as a GridSignal; NaN where the window
//     [t - w/2, t + w/2] does not fit inside one run (so also outside the usable span).
//   medianPeriod(stamps) needs at least 2 stamps; signalWindow gives w = max(rate_window_s, two
//     periods of the slower stream).
#pragma once

#include <functional>
#include <vector>

#include "grid_signal.h"
#include "obscal/core/trajectory.h"
#include "obscal/initialization/time_offset.h"

namespace obscal::detail {

// The signal over the window [from, to], both inside one gap-free run of the stream.
using WindowedSignal = std::function<double(Timestamp from, Timestamp to)>;

// A gap-free stretch of stamps.
struct Run {
  Timestamp begin;
  Timestamp end;
};

struct SignalStream {
  const char* name;  // for messages, e.g. "|omega_b|"
  double median_period_s;
  std::vector<Run> runs;      // gap-free stretches at least one window long, in time order
  Timestamp usable_begin_ns;  // first and last time a window fits: runs.front().begin + w/2, ...
  Timestamp usable_end_ns;
  WindowedSignal value;
};

double medianPeriod(const std::vector<Timestamp>& stamps);
std::vector<Timestamp> stampsOf(const Trajectory& trajectory);
double signalWindow(const TimeOffsetSearch& search, double period_b, double period_c);

SignalStream makeSignalStream(const char* name, const std::vector<Timestamp>& stamps, double median_period_s,
                              double window_s, WindowedSignal value);

GridSignal sampleSignal(const SignalStream& stream, Timestamp origin_ns, double offset_s, double h, std::int64_t first,
                        std::int64_t last, double window_s);

}  // namespace obscal::detail
