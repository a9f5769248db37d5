#include "obscal/initialization/time_offset.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "lag_search.h"
#include "off_grid_refinement.h"
#include "obscal/core/errors.h"
#include "signal_stream.h"
#include "time_arithmetic.h"

namespace obscal {
namespace {

void validate(const TimeOffsetSearch& s) {
  auto finite = [](double v) { return std::isfinite(v); };
  if (!finite(s.min_s) || !finite(s.max_s) || s.min_s >= s.max_s) {
    std::ostringstream o;
    o << "TimeOffsetSearch: need finite bounds min_s < max_s (an infinite range cannot be searched; give the "
         "range the clocks can differ by), got ["
      << s.min_s << ", " << s.max_s << "]";
    throw InvalidArgument(o.str());
  }
  if (!finite(s.resolution_s) || s.resolution_s < 0.0) {
    throw InvalidArgument("TimeOffsetSearch: resolution_s must be >= 0 (0 = automatic), got " +
                          std::to_string(s.resolution_s));
  }
  if (s.max_coarse_lags < 16) {
    throw InvalidArgument("TimeOffsetSearch: max_coarse_lags must be >= 16, got " + std::to_string(s.max_coarse_lags));
  }
  if (!finite(s.min_overlap_s) || s.min_overlap_s <= 0.0 || !finite(s.rate_window_s) || s.rate_window_s < 0.0 ||
      !finite(s.min_signal_std) || s.min_signal_std < 0.0 || !finite(s.flatness_window_s) ||
      s.flatness_window_s < 0.0 || !finite(s.min_correlation) || !finite(s.min_peak_margin) ||
      s.min_peak_margin < 0.0) {
    throw InvalidArgument(
        "TimeOffsetSearch: thresholds must be finite, min_overlap_s > 0, rate_window_s, min_signal_std, "
        "flatness_window_s and min_peak_margin >= 0");
  }
}

// Spans in seconds relative to a common origin: body [b0, b1], global [c0, c1].
struct Spans {
  double b0, b1, c0, c1;
  // Overlap of [b0 - tau, b1 - tau] with [c0, c1].
  double overlap(double tau) const { return std::min(c1, b1 - tau) - std::max(c0, b0 - tau); }
  // Longest overlap for tau in [lo, hi]: the overlap is concave and piecewise linear in tau, so its
  // maximum is at a breakpoint or an end of the range.
  double maxOverlap(double lo, double hi) const {
    double best = std::max(overlap(lo), overlap(hi));
    for (double tau : {b0 - c0, b1 - c1, b1 - c0, b0 - c1}) {
      if (tau > lo && tau < hi) best = std::max(best, overlap(tau));
    }
    return best;
  }
};

CorrelationPoint atTau(const detail::LagPoint& p, double lo, double h) { return {lo + p.lag * h, p.ncc, p.overlap_s}; }

TimeOffsetEstimate estimate(const detail::SignalStream& b, const detail::SignalStream& c, const TimeOffsetSearch& search, double window_s) {
  TimeOffsetEstimate out;
  const double h = search.resolution_s > 0.0 ? search.resolution_s : std::min(b.median_period_s, c.median_period_s);
  out.resolution_s = h;
  const double m = search.min_overlap_s;

  if (b.runs.empty() || c.runs.empty()) {
    out.refusal = TimeOffsetRefusal::kOverlapTooShort;
    out.reason = std::string("overlap too short: ") + (b.runs.empty() ? b.name : c.name) +
                 " has no stretch without gaps as long as the " + std::to_string(window_s) + " s signal window";
    return out;
  }
  const Timestamp origin = c.usable_begin_ns;
  const Spans spans{detail::secondsBetween(b.usable_begin_ns, origin), detail::secondsBetween(b.usable_end_ns, origin),
                    0.0, detail::secondsBetween(c.usable_end_ns, origin)};
  // The shifts searched: the user's range widened by the guard band (so a correlation still rising
  // beyond a bound is seen as such), cut to where the usable spans overlap by at least m.
  const double guard = std::max(kBoundGuardMin_s, kBoundGuardFraction * (search.max_s - search.min_s));
  const double lo = std::max(search.min_s - guard, spans.b0 - spans.c1 + m);
  const double hi = std::min(search.max_s + guard, spans.b1 - spans.c0 - m);
  if (!(lo < hi) || lo >= search.max_s || hi <= search.min_s) {
    std::ostringstream o;
    o << "overlap too short: for tau_bc in [" << search.min_s << ", " << search.max_s << "] s the streams overlap "
      << "by at most " << std::max(spans.maxOverlap(search.min_s, search.max_s), 0.0) << " s, need "
      << m << " s (min_overlap_s)";
    out.refusal = TimeOffsetRefusal::kOverlapTooShort;
    out.reason = o.str();
    return out;
  }
  // Counts in double first: with a tiny resolution_s they may not fit in an integer.
  const double lag_count = std::floor((hi - lo) / h);
  if (lag_count < 2.0) {
    std::ostringstream o;
    o << "peak at the edge of the search range: the shifts [" << lo << ", " << hi << "] s with enough overlap span "
      << "fewer than 2 grid steps of " << h << " s, so no peak inside can be told apart";
    out.refusal = TimeOffsetRefusal::kPeakAtBound;
    out.reason = o.str();
    return out;
  }
  // Grids over only what some shift in [lo, hi] can pair: global times [max(c0, b0 - hi),
  // min(c1, b1 - lo)] on origin + j h, body times [max(b0, c0 + lo), min(b1, c1 + hi)] on
  // origin + lo + i h, so body sample i + L pairs with global sample j = i at tau = lo + L h.
  const double j0 = std::ceil(std::max(spans.c0, spans.b0 - hi) / h);
  const double j1 = std::floor(std::min(spans.c1, spans.b1 - lo) / h);
  const double i0 = std::ceil((std::max(spans.b0, spans.c0 + lo) - lo) / h);
  const double i1 = std::floor((std::min(spans.b1, spans.c1 + hi) - lo) / h);
  const double samples = std::max({i1 - i0 + 1.0, j1 - j0 + 1.0, lag_count});
  if (!(samples <= static_cast<double>(kMaxGridSamples))) {
    std::ostringstream o;
    o << "search too large: the grid of spacing " << h << " s over the usable overlap needs " << samples
      << " samples (or lags) > kMaxGridSamples " << kMaxGridSamples << " (usable spans " << spans.b1 - spans.b0
      << " s of " << b.name << " and " << spans.c1 - spans.c0 << " s of " << c.name
      << "; check the stamps for a stray value, or narrow the search range / coarsen resolution_s)";
    out.refusal = TimeOffsetRefusal::kSearchTooLarge;
    out.reason = o.str();
    return out;
  }
  const auto index = [](double v) { return static_cast<std::int64_t>(v); };
  const detail::GridSignal x = detail::sampleSignal(b, origin, lo, h, index(i0), index(i1), window_s);
  const detail::GridSignal y = detail::sampleSignal(c, origin, 0.0, h, index(j0), index(j1), window_s);
  const std::size_t flatness = static_cast<std::size_t>(std::llround(search.flatness_window_s / h));
  for (const auto& [stream, signal] : {std::pair{&b, &x}, std::pair{&c, &y}}) {
    const double std_dev = detail::smoothedStd(signal->values, flatness);
    if (std_dev < search.min_signal_std) {
      std::ostringstream o;
      o << "signal too flat: std of " << stream->name << " (after a " << search.flatness_window_s
        << " s moving average) is " << std_dev << " < min_signal_std " << search.min_signal_std
        << " (constant or no motion does not fix the time offset)";
      out.refusal = TimeOffsetRefusal::kSignalTooFlat;
      out.reason = o.str();
      return out;
    }
  }

  detail::LagSearchSettings settings;
  settings.spacing_s = h;
  settings.max_lag = index(lag_count);
  settings.max_coarse_lags = search.max_coarse_lags;
  settings.min_overlap_s = m;
  settings.min_correlation = search.min_correlation;
  settings.min_peak_margin = search.min_peak_margin;
  const detail::LagSearchResult lag = detail::searchLag(x, y, settings);
  out.coarse_resolution_s = lag.coarse_spacing_s;
  for (const detail::LagPoint& p : lag.coarse_curve) out.coarse_curve.push_back(atTau(p, lo, h));
  if (lag.peak) out.peak = atTau(*lag.peak, lo, h);
  if (lag.runner_up) out.runner_up = atTau(*lag.runner_up, lo, h);
  out.correlation = lag.peak ? lag.peak->ncc : 0.0;
  out.refusal = lag.refusal;
  if (lag.refusal == TimeOffsetRefusal::kNone) {
    if (const auto refined =
            detail::refineOffGrid(b, origin, y, h, window_s, m, out.peak->tau_bc_s, lo, lo + lag_count * h)) {
      out.peak = CorrelationPoint{refined->lag, refined->ncc, refined->overlap_s};
      out.correlation = refined->ncc;
    }
  }
  // A peak beyond a user bound (in the guard band), or at an edge of the searched shifts, is no
  // estimate: the offset is reported at the bound, never outside [min_s, max_s].
  const bool beyond = out.peak && (out.peak->tau_bc_s < search.min_s || out.peak->tau_bc_s > search.max_s);
  if (beyond || lag.refusal == TimeOffsetRefusal::kPeakAtBound) {
    const bool lower = beyond ? out.peak->tau_bc_s < search.min_s : lag.bound == detail::LagBound::kFirst;
    out.refusal = TimeOffsetRefusal::kPeakAtBound;
    out.peak_bound = beyond ? (lower ? SearchBound::kLower : SearchBound::kUpper) : SearchBound::kNone;
    out.tau_bc_s = std::clamp(out.peak->tau_bc_s, search.min_s, search.max_s);
    std::ostringstream o;
    o << std::setprecision(8) << "peak at the edge of the search range: the correlation is highest ("
      << out.correlation << ") at tau_bc = " << out.peak->tau_bc_s << " s, ";
    if (beyond) {
      o << (lower ? "below the lower bound min_s " : "above the upper bound max_s ")
        << (lower ? search.min_s : search.max_s) << " s";
    } else {
      o << (lower ? "the smallest" : "the largest") << " shift with " << m << " s of overlap";
    }
    o << "; the true offset may lie outside [" << search.min_s << ", " << search.max_s << "] s (estimate held at "
      << out.tau_bc_s << " s)";
    out.reason = o.str();
    return out;
  }
  if (lag.refusal != TimeOffsetRefusal::kNone) {
    out.reason = lag.reason;
    return out;
  }
  out.ok = true;
  out.tau_bc_s = out.peak->tau_bc_s;
  std::ostringstream o;
  o << std::setprecision(9) << "tau_bc = " << out.tau_bc_s << " s from " << b.name << " vs " << c.name
    << std::setprecision(4) << ", correlation " << out.correlation << " over " << out.peak->overlap_s << " s, grid "
    << h << " s";
  if (out.runner_up) o << "; runner-up " << out.runner_up->ncc << " at " << out.runner_up->tau_bc_s << " s";
  out.reason = o.str();
  return out;
}

}  // namespace

TimeOffsetEstimate estimateTimeOffsetFromRotationRates(const Trajectory& local_T_ob, const Trajectory& global_T_ac,
                                                       const TimeOffsetSearch& search) {
  validate(search);
  const std::vector<Timestamp> stamps_b = detail::stampsOf(local_T_ob), stamps_c = detail::stampsOf(global_T_ac);
  const double period_b = detail::medianPeriod(stamps_b), period_c = detail::medianPeriod(stamps_c);
  const double window_s = detail::signalWindow(search, period_b, period_c);
  // |Log(C(from)^T C(to))| / (to - from): the mean rate magnitude over the window.
  const auto rate = [](const Trajectory& T) {
    return [&T](Timestamp from, Timestamp to) {
      return (T.poseAt(from).rotation().inverse() * T.poseAt(to).rotation()).Log().norm() /
             detail::secondsBetween(to, from);
    };
  };
  const detail::SignalStream b = detail::makeSignalStream("|omega_b|", stamps_b, period_b, window_s, rate(local_T_ob));
  const detail::SignalStream c = detail::makeSignalStream("|omega_c|", stamps_c, period_c, window_s, rate(global_T_ac));
  return estimate(b, c, search, window_s);
}

TimeOffsetEstimate estimateTimeOffsetFromSpeeds(const Trajectory& local_T_ob,
                                                const std::vector<StampedPosition>& global_r_ca_a,
                                                const TimeOffsetSearch& search) {
  validate(search);
  if (global_r_ca_a.size() < 2) {
    throw InvalidArgument("estimateTimeOffsetFromSpeeds: needs at least 2 positions, got " +
                          std::to_string(global_r_ca_a.size()));
  }
  // A position-only trajectory interpolates the positions the same way as the poses.
  std::vector<StampedPose> poses;
  for (const StampedPosition& p : global_r_ca_a) poses.push_back({p.t_ns, SE3(SO3::Identity(), p.r)});
  const Trajectory positions(std::move(poses));
  const std::vector<Timestamp> stamps_b = detail::stampsOf(local_T_ob), stamps_c = detail::stampsOf(positions);
  const double period_b = detail::medianPeriod(stamps_b), period_c = detail::medianPeriod(stamps_c);
  const double window_s = detail::signalWindow(search, period_b, period_c);
  // |r(to) - r(from)| / (to - from): the mean speed over the window (a lower bound on it).
  const auto speed = [](const Trajectory& T) {
    return [&T](Timestamp from, Timestamp to) {
      return (T.poseAt(to).translation() - T.poseAt(from).translation()).norm() / detail::secondsBetween(to, from);
    };
  };
  const detail::SignalStream b = detail::makeSignalStream("|v_bo_o|", stamps_b, period_b, window_s, speed(local_T_ob));
  const detail::SignalStream c = detail::makeSignalStream("|v_ca_a|", stamps_c, period_c, window_s, speed(positions));
  return estimate(b, c, search, window_s);
}

}  // namespace obscal
