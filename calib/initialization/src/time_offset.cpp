#include "obscal/initialization/time_offset.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <iomanip>
#include <sstream>

#include "lag_search.h"
#include "obscal/core/errors.h"

namespace obscal {
namespace {

using Signal = std::function<double(Timestamp)>;

struct Stream {
  const char* name;  // for messages, e.g. "|omega_b|"
  Timestamp start_ns;
  Timestamp end_ns;
  double median_period_s;
  Signal value;
};

double medianPeriod(std::vector<Timestamp> stamps) {
  std::vector<double> periods;
  for (std::size_t k = 1; k < stamps.size(); ++k) periods.push_back(toSeconds(stamps[k] - stamps[k - 1]));
  std::nth_element(periods.begin(), periods.begin() + static_cast<std::ptrdiff_t>(periods.size() / 2), periods.end());
  return periods[periods.size() / 2];
}

std::vector<Timestamp> stampsOf(const Trajectory& trajectory) {
  std::vector<Timestamp> stamps;
  for (const StampedPose& p : trajectory.poses()) stamps.push_back(p.t_ns);
  return stamps;
}

void validate(const TimeOffsetSearch& s) {
  auto finite = [](double v) { return std::isfinite(v); };
  if (!finite(s.min_s) || !finite(s.max_s) || s.min_s >= s.max_s) {
    std::ostringstream o;
    o << "TimeOffsetSearch: need finite min_s < max_s, got [" << s.min_s << ", " << s.max_s << "]";
    throw InvalidArgument(o.str());
  }
  if (!finite(s.resolution_s) || s.resolution_s < 0.0) {
    throw InvalidArgument("TimeOffsetSearch: resolution_s must be >= 0 (0 = automatic), got " +
                          std::to_string(s.resolution_s));
  }
  if (s.max_coarse_lags < 16) {
    throw InvalidArgument("TimeOffsetSearch: max_coarse_lags must be >= 16, got " + std::to_string(s.max_coarse_lags));
  }
  if (!finite(s.min_overlap_s) || s.min_overlap_s <= 0.0 || !finite(s.min_overlap_fraction) ||
      s.min_overlap_fraction < 0.0 || s.min_overlap_fraction > 1.0 || !finite(s.min_signal_std) ||
      s.min_signal_std < 0.0 || !finite(s.flatness_window_s) || s.flatness_window_s < 0.0 ||
      !finite(s.min_correlation) || !finite(s.min_peak_margin) || s.min_peak_margin < 0.0) {
    throw InvalidArgument(
        "TimeOffsetSearch: thresholds must be finite, min_overlap_s > 0, min_overlap_fraction in [0, 1], "
        "min_signal_std, flatness_window_s and min_peak_margin >= 0");
  }
}

// Samples a stream at origin_ns + offset_s + i h for every i whose time lies in the stream's span.
detail::GridSignal sample(const Stream& stream, Timestamp origin_ns, double offset_s, double h) {
  detail::GridSignal g;
  const double from = toSeconds(stream.start_ns - origin_ns) - offset_s;
  const double to = toSeconds(stream.end_ns - origin_ns) - offset_s;
  g.first = static_cast<std::int64_t>(std::ceil(from / h));
  const std::int64_t last = static_cast<std::int64_t>(std::floor(to / h));
  for (std::int64_t i = g.first; i <= last; ++i) {
    // Rounding to nanoseconds may step just outside the span at its ends.
    const Timestamp t = std::clamp(origin_ns + fromSeconds(offset_s + static_cast<double>(i) * h), stream.start_ns,
                                   stream.end_ns);
    g.values.push_back(stream.value(t));
  }
  return g;
}

// Standard deviation after a moving average over `window` samples, so white sensor noise does not
// pass for excitation.
double smoothedStd(const std::vector<double>& v, std::size_t window) {
  window = std::max<std::size_t>(1, std::min(window, v.size()));
  std::vector<double> prefix(v.size() + 1, 0.0);
  for (std::size_t k = 0; k < v.size(); ++k) prefix[k + 1] = prefix[k] + v[k];
  std::vector<double> smooth;
  for (std::size_t k = 0; k + window <= v.size(); ++k) {
    smooth.push_back((prefix[k + window] - prefix[k]) / static_cast<double>(window));
  }
  double mean = 0.0, sq = 0.0;
  for (double s : smooth) mean += s;
  mean /= static_cast<double>(smooth.size());
  for (double s : smooth) sq += (s - mean) * (s - mean);
  return std::sqrt(sq / static_cast<double>(smooth.size()));
}

// Longest overlap of [b0 - tau, b1 - tau] with [c0, c1] for tau in [min_s, max_s]. The overlap is
// concave and piecewise linear in tau, so its maximum is at a breakpoint or an end of the range.
double maxOverlap(const Stream& b, const Stream& c, double min_s, double max_s) {
  auto overlap = [&](double tau) {
    const double hi = std::min(toSeconds(c.end_ns), toSeconds(b.end_ns) - tau);
    const double lo = std::max(toSeconds(c.start_ns), toSeconds(b.start_ns) - tau);
    return hi - lo;
  };
  double best = std::max(overlap(min_s), overlap(max_s));
  for (double tau : {toSeconds(b.start_ns - c.start_ns), toSeconds(b.end_ns - c.end_ns),
                     toSeconds(b.end_ns - c.start_ns), toSeconds(b.start_ns - c.end_ns)}) {
    if (tau > min_s && tau < max_s) best = std::max(best, overlap(tau));
  }
  return best;
}

TimeOffsetEstimate estimate(const Stream& b, const Stream& c, const TimeOffsetSearch& search) {
  TimeOffsetEstimate out;
  const double h = search.resolution_s > 0.0 ? search.resolution_s : std::min(b.median_period_s, c.median_period_s);
  out.resolution_s = h;

  const double span_b = toSeconds(b.end_ns - b.start_ns), span_c = toSeconds(c.end_ns - c.start_ns);
  const double min_overlap = std::max(search.min_overlap_s, search.min_overlap_fraction * std::min(span_b, span_c));
  const double reachable = maxOverlap(b, c, search.min_s, search.max_s);
  if (reachable < min_overlap) {
    std::ostringstream o;
    o << "overlap too short: for tau_bc in [" << search.min_s << ", " << search.max_s << "] s the streams overlap "
      << "by at most " << std::max(reachable, 0.0) << " s, need " << min_overlap
      << " s (max of min_overlap_s and min_overlap_fraction of the shorter span)";
    out.reason = o.str();
    return out;
  }

  // Body grid shifted by min_s: body sample i + L pairs with global sample i at tau = min_s + L h.
  const detail::GridSignal x = sample(b, c.start_ns, search.min_s, h);
  const detail::GridSignal y = sample(c, c.start_ns, 0.0, h);
  const std::size_t window = static_cast<std::size_t>(std::llround(search.flatness_window_s / h));
  for (const auto& [stream, signal] : {std::pair{&b, &x}, std::pair{&c, &y}}) {
    const double std_dev = signal->values.size() >= 2 ? smoothedStd(signal->values, window) : 0.0;
    if (std_dev < search.min_signal_std) {
      std::ostringstream o;
      o << "signal too flat: std of " << stream->name << " (after a " << search.flatness_window_s
        << " s moving average) is " << std_dev << " < min_signal_std " << search.min_signal_std
        << " (constant or no motion does not fix the time offset)";
      out.reason = o.str();
      return out;
    }
  }

  detail::LagSearchSettings settings;
  settings.spacing_s = h;
  settings.max_lag = static_cast<std::int64_t>(std::floor((search.max_s - search.min_s) / h));
  settings.max_coarse_lags = search.max_coarse_lags;
  settings.min_overlap_s = min_overlap;
  settings.min_correlation = search.min_correlation;
  settings.min_peak_margin = search.min_peak_margin;
  const detail::LagSearchResult lag = detail::searchLag(x, y, settings);
  out.correlation = lag.correlation;
  if (!lag.ok) {
    out.reason = lag.reason;
    return out;
  }
  out.ok = true;
  out.tau_bc_s = search.min_s + lag.lag * h;
  std::ostringstream o;
  o << std::setprecision(6) << "tau_bc = " << out.tau_bc_s << " s from " << b.name << " vs " << c.name
    << ", correlation " << out.correlation << ", grid " << h << " s";
  out.reason = o.str();
  return out;
}

}  // namespace

TimeOffsetEstimate estimateTimeOffsetFromRotationRates(const Trajectory& local_T_ob, const Trajectory& global_T_ac,
                                                       const TimeOffsetSearch& search) {
  validate(search);
  const Stream b{"|omega_b|", local_T_ob.startTime(), local_T_ob.endTime(), medianPeriod(stampsOf(local_T_ob)),
                 [&](Timestamp t) { return local_T_ob.angularVelocityBody(t).norm(); }};
  const Stream c{"|omega_c|", global_T_ac.startTime(), global_T_ac.endTime(), medianPeriod(stampsOf(global_T_ac)),
                 [&](Timestamp t) { return global_T_ac.angularVelocityBody(t).norm(); }};
  return estimate(b, c, search);
}

TimeOffsetEstimate estimateTimeOffsetFromSpeeds(const Trajectory& local_T_ob,
                                                const std::vector<StampedPosition>& global_r_ca_a,
                                                const TimeOffsetSearch& search) {
  validate(search);
  if (global_r_ca_a.size() < 2) {
    throw InvalidArgument("estimateTimeOffsetFromSpeeds: needs at least 2 positions, got " +
                          std::to_string(global_r_ca_a.size()));
  }
  // A position-only trajectory gives the speed through the same (C^1 Hermite) differentiation.
  std::vector<StampedPose> poses;
  for (const StampedPosition& p : global_r_ca_a) poses.push_back({p.t_ns, SE3(SO3::Identity(), p.r)});
  const Trajectory positions(std::move(poses));
  const Stream b{"|v_bo_o|", local_T_ob.startTime(), local_T_ob.endTime(), medianPeriod(stampsOf(local_T_ob)),
                 [&](Timestamp t) { return local_T_ob.linearVelocityWorld(t).norm(); }};
  const Stream c{"|v_ca_a|", positions.startTime(), positions.endTime(), medianPeriod(stampsOf(positions)),
                 [&](Timestamp t) { return positions.linearVelocityWorld(t).norm(); }};
  return estimate(b, c, search);
}

}  // namespace obscal
