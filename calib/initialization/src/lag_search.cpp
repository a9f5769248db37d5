#include "lag_search.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "grid_correlation.h"

namespace obscal::detail {
namespace {

constexpr double kMinusInfinity = -std::numeric_limits<double>::infinity();
// Finer levels search this many lags either side of the doubled coarse peak: a box-averaged
// level's correlation is the finer one smoothed over about one coarse step, so its peak moves by
// less than that.
constexpr std::int64_t kRefineHalfWidth = 3;
// See the ambiguity rule in searchLag.
constexpr double kComparableOverlap = 0.5;
// Significance test (see searchLag): the margin above the expected maximum of the chance
// significance over the independent shifts.
constexpr double kSignificanceMargin = 2.0;

std::string seconds(double s) {
  std::ostringstream o;
  o << std::setprecision(6) << s << " s";
  return o.str();
}

}  // namespace

std::optional<LagPoint> correlationAt(const GridSignal& x, const GridSignal& y, std::int64_t lag, double spacing_s,
                                      double min_overlap_s) {
  const Correlation c = Correlator(centred(x), centred(y), spacing_s, min_overlap_s).at(lag);
  if (!c.valid()) return std::nullopt;
  return LagPoint{static_cast<double>(lag), c.ncc, c.overlap_s};
}

LagSearchResult searchLag(const GridSignal& x_in, const GridSignal& y_in, const LagSearchSettings& settings) {
  LagSearchResult result;
  const double h0 = settings.spacing_s;
  int levels = 0;
  while (static_cast<std::size_t>((settings.max_lag >> levels) + 1) > settings.max_coarse_lags) ++levels;

  std::vector<GridSignal> xs{centred(x_in)}, ys{centred(y_in)};
  for (int k = 1; k <= levels; ++k) {
    xs.push_back(decimate(xs.back()));
    ys.push_back(decimate(ys.back()));
  }
  auto correlator = [&](int level) {
    return Correlator(xs[static_cast<std::size_t>(level)], ys[static_cast<std::size_t>(level)],
                      h0 * std::ldexp(1.0, level), settings.min_overlap_s);
  };
  const double coarse_scale = std::ldexp(1.0, levels);  // finest lags per coarse lag

  // Exhaustive search at the coarsest level, the peak chosen by evidence.
  const std::int64_t coarse_max_lag = settings.max_lag >> levels;
  result.coarse_spacing_s = h0 * coarse_scale;
  const Correlator coarse = correlator(levels);
  std::vector<Correlation> curve(static_cast<std::size_t>(coarse_max_lag + 1));
  std::vector<double> z(curve.size(), kMinusInfinity);
  std::int64_t best = -1;
  for (std::int64_t lag = 0; lag <= coarse_max_lag; ++lag) {
    const std::size_t k = static_cast<std::size_t>(lag);
    curve[k] = coarse.at(lag);
    z[k] = evidence(curve[k]);
    if (!curve[k].valid()) continue;
    result.coarse_curve.push_back({static_cast<double>(lag) * coarse_scale, curve[k].ncc, curve[k].overlap_s});
    if (best < 0 || z[k] > z[static_cast<std::size_t>(best)]) best = lag;
  }
  if (best < 0) {
    result.refusal = TimeOffsetRefusal::kOverlapTooShort;
    result.reason = "overlap too short: no offset in the search range overlaps the streams by at least " +
                    seconds(settings.min_overlap_s) + " of samples present in both";
    return result;
  }
  const Correlation best_c = curve[static_cast<std::size_t>(best)];
  result.peak = LagPoint{static_cast<double>(best) * coarse_scale, best_c.ncc, best_c.overlap_s};

  // The peak's lobe: outwards from the best while the evidence stays above the floor (that of
  // NCC best - margin at the best's overlap) or keeps falling. A local maximum outside it is a
  // separate peak; one above the floor rivals the best (a dip below the floor lies between them).
  const double floor_z = evidence(best_c.ncc - settings.min_peak_margin, best_c.overlap_s);
  auto zAt = [&](std::int64_t lag) {
    return lag < 0 || lag > coarse_max_lag ? kMinusInfinity : z[static_cast<std::size_t>(lag)];
  };
  std::int64_t lo = best, hi = best;
  while (lo > 0 && zAt(lo - 1) > kMinusInfinity && (zAt(lo - 1) > floor_z || zAt(lo - 1) <= zAt(lo))) --lo;
  while (hi < coarse_max_lag && zAt(hi + 1) > kMinusInfinity && (zAt(hi + 1) > floor_z || zAt(hi + 1) <= zAt(hi))) {
    ++hi;
  }
  // The runner-up is the strongest separate peak by evidence. A separate peak makes the best
  // ambiguous if its evidence comes above the floor, or, when its overlap is comparable (at least
  // kComparableOverlap of the best's), if its NCC comes within the margin: comparable overlaps
  // compare by NCC as they are (periodic motion repeats it), while the NCC of a much shorter
  // overlap is mostly chance and only its evidence counts.
  std::int64_t rival = -1, ambiguous = -1;
  for (std::int64_t lag = 0; lag <= coarse_max_lag; ++lag) {
    if (lag >= lo && lag <= hi) continue;
    const double v = zAt(lag);
    if (v == kMinusInfinity || v < zAt(lag - 1) || v < zAt(lag + 1)) continue;
    if (rival < 0 || v > zAt(rival)) rival = lag;
    const Correlation& c = curve[static_cast<std::size_t>(lag)];
    const bool rivals = v > floor_z || (c.overlap_s >= kComparableOverlap * best_c.overlap_s &&
                                        c.ncc > best_c.ncc - settings.min_peak_margin);
    if (rivals && (ambiguous < 0 || c.ncc > curve[static_cast<std::size_t>(ambiguous)].ncc)) ambiguous = lag;
  }
  if (rival >= 0) {
    const Correlation& r = curve[static_cast<std::size_t>(rival)];
    result.runner_up = LagPoint{static_cast<double>(rival) * coarse_scale, r.ncc, r.overlap_s};
  }

  // Refinement level by level around the doubled peak, by NCC (the overlap barely changes over
  // a few lags, so the evidence would pick the same lag).
  const std::int64_t coarse_best = best;
  Correlation best_value = best_c;
  for (int level = levels - 1; level >= 0; --level) {
    const std::int64_t max_lag = settings.max_lag >> level;
    const Correlator fine = correlator(level);
    const std::int64_t centre = 2 * best;
    std::int64_t next = -1;
    Correlation next_value;
    for (std::int64_t lag = std::max<std::int64_t>(0, centre - kRefineHalfWidth);
         lag <= std::min(max_lag, centre + kRefineHalfWidth); ++lag) {
      const Correlation v = fine.at(lag);
      if (v.valid() && (next < 0 || v.ncc > next_value.ncc)) {
        next = lag;
        next_value = v;
      }
    }
    if (next < 0) {
      result.refusal = TimeOffsetRefusal::kOverlapTooShort;
      result.reason = "overlap too short at the finer levels of the search";
      return result;
    }
    best = next;
    best_value = next_value;
  }

  // A peak at a bound is reported as such before the other refusals: the correlation there says nothing about the
  // offset outside the range.
  if (best == 0 || best == settings.max_lag) {
    result.peak = LagPoint{static_cast<double>(best), best_value.ncc, best_value.overlap_s};
    result.bound = best == 0 ? LagBound::kFirst : LagBound::kLast;
    result.refusal = TimeOffsetRefusal::kPeakAtBound;
    result.reason = "peak at the edge of the search range (offset " + seconds(static_cast<double>(best) * h0) +
                    " from its start): the true offset may lie outside it";
    return result;
  }
  // Sub-sample peak: vertex of the parabola through the peak and its neighbours.
  const Correlator finest = correlator(0);
  const Correlation left = finest.at(best - 1), right = finest.at(best + 1);
  double offset = 0.0;
  if (left.valid() && right.valid()) {
    const double curvature = left.ncc - 2.0 * best_value.ncc + right.ncc;
    if (curvature < 0.0) offset = std::clamp(0.5 * (left.ncc - right.ncc) / curvature, -0.5, 0.5);
  }
  result.peak = LagPoint{static_cast<double>(best) + offset, best_value.ncc, best_value.overlap_s};

  if (best_c.ncc < settings.min_correlation) {
    std::ostringstream o;
    o << "correlation too low: best normalised correlation (coarse level) " << best_c.ncc << " (over " << best_c.overlap_s
      << " s) < min_correlation " << settings.min_correlation;
    result.refusal = TimeOffsetRefusal::kCorrelationTooLow;
    result.reason = o.str();
    return result;
  }
  if (ambiguous >= 0) {
    const Correlation& a = curve[static_cast<std::size_t>(ambiguous)];
    std::ostringstream o;
    o << "peak ambiguous: a separate peak " << seconds(static_cast<double>(ambiguous - coarse_best) * result.coarse_spacing_s)
      << " from the best has correlation " << a.ncc << " over " << a.overlap_s << " s vs " << best_c.ncc << " over "
      << best_c.overlap_s << " s (margin < " << settings.min_peak_margin << "; periodic motion?)";
    result.refusal = TimeOffsetRefusal::kPeakAmbiguous;
    result.reason = o.str();
    return result;
  }
  // Significance: with n independent samples in the overlap (overlap / t, t from the signals'
  // autocorrelation), atanh(NCC) sqrt(n - 3) of unrelated signals is standard normal; over the
  // range / t independent shifts its maximum is about sqrt(2 ln(range / t)). A peak less than
  // kSignificanceMargin above that could be chance: too few data (e.g. a streaming caller that has
  // seen only seconds of overlap at any shift) must not pass for an estimate.
  const double t = independenceTime(xs.back(), ys.back(), result.coarse_spacing_s);
  const double significance =
      std::atanh(std::min(best_c.ncc, 1.0 - 1e-12)) * std::sqrt(std::max(0.0, best_c.overlap_s / t - 3.0));
  const double range_s = static_cast<double>(settings.max_lag) * h0;
  const double required = std::sqrt(2.0 * std::log(std::max(2.0, range_s / t))) + kSignificanceMargin;
  if (significance < required) {
    std::ostringstream o;
    o << "evidence too weak: correlation " << best_c.ncc << " over " << best_c.overlap_s << " s (one independent "
      << "sample per " << t << " s) has significance " << significance << " < " << required
      << ", which chance reaches over a " << range_s << " s search: more overlapping data are needed";
    result.refusal = TimeOffsetRefusal::kEvidenceTooWeak;
    result.reason = o.str();
    return result;
  }
  return result;
}

}  // namespace obscal::detail
