#include "lag_search.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace obscal::detail {
namespace {

constexpr double kInvalid = std::numeric_limits<double>::quiet_NaN();
// Finer levels search this many lags either side of the doubled coarse peak: a box-averaged
// level's correlation is the finer one smoothed over about one coarse step, so its peak moves by
// less than that.
constexpr std::int64_t kRefineHalfWidth = 3;

std::int64_t floorDiv2(std::int64_t v) { return v >= 0 ? v / 2 : -((-v + 1) / 2); }

// Halves the rate: sample m averages samples 2m and 2m+1 of the finer level (both grids shift by
// half a fine step, so lags keep their meaning: a lag L here is lag 2L below).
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

// NCC of x and y at one lag, over their overlap; kInvalid if the overlap is shorter than min_count.
class Correlator {
 public:
  Correlator(const GridSignal& x, const GridSignal& y, std::int64_t min_count) : x_(x), y_(y), min_count_(min_count) {
    prefix(x_.values, &sx_, &sxx_);
    prefix(y_.values, &sy_, &syy_);
  }

  double at(std::int64_t lag) const {
    const std::int64_t x_end = x_.first + static_cast<std::int64_t>(x_.values.size());
    const std::int64_t y_end = y_.first + static_cast<std::int64_t>(y_.values.size());
    const std::int64_t j0 = std::max(y_.first, x_.first - lag);
    const std::int64_t j1 = std::min(y_end, x_end - lag);
    const std::int64_t n = j1 - j0;
    if (n < std::max<std::int64_t>(min_count_, 2)) return kInvalid;
    const std::size_t ya = static_cast<std::size_t>(j0 - y_.first), yb = static_cast<std::size_t>(j1 - y_.first);
    const std::size_t xa = static_cast<std::size_t>(j0 + lag - x_.first), xb = xa + static_cast<std::size_t>(n);
    double sxy = 0.0;
    for (std::size_t k = 0; k < static_cast<std::size_t>(n); ++k) sxy += x_.values[xa + k] * y_.values[ya + k];
    const double dn = static_cast<double>(n);
    const double mx = (sx_[xb] - sx_[xa]) / dn, my = (sy_[yb] - sy_[ya]) / dn;
    const double vx = (sxx_[xb] - sxx_[xa]) / dn - mx * mx;
    const double vy = (syy_[yb] - syy_[ya]) / dn - my * my;
    if (vx <= 0.0 || vy <= 0.0) return kInvalid;
    return (sxy / dn - mx * my) / std::sqrt(vx * vy);
  }

 private:
  static void prefix(const std::vector<double>& v, std::vector<double>* s, std::vector<double>* ss) {
    s->assign(v.size() + 1, 0.0);
    ss->assign(v.size() + 1, 0.0);
    for (std::size_t k = 0; k < v.size(); ++k) {
      (*s)[k + 1] = (*s)[k] + v[k];
      (*ss)[k + 1] = (*ss)[k] + v[k] * v[k];
    }
  }
  const GridSignal& x_;
  const GridSignal& y_;
  std::int64_t min_count_;
  std::vector<double> sx_, sxx_, sy_, syy_;
};

// Removes the common mean so the running sums of squares do not lose precision.
GridSignal centred(GridSignal s) {
  double mean = 0.0;
  for (double v : s.values) mean += v;
  mean /= static_cast<double>(std::max<std::size_t>(s.values.size(), 1));
  for (double& v : s.values) v -= mean;
  return s;
}

std::string seconds(double s) {
  std::ostringstream o;
  o << std::setprecision(6) << s << " s";
  return o.str();
}

}  // namespace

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
  auto minCount = [&](int level) {
    return static_cast<std::int64_t>(std::ceil(settings.min_overlap_s / (h0 * std::ldexp(1.0, level))));
  };

  // Exhaustive search at the coarsest level.
  const std::int64_t coarse_max_lag = settings.max_lag >> levels;
  const double coarse_h = h0 * std::ldexp(1.0, levels);
  const Correlator coarse(xs[static_cast<std::size_t>(levels)], ys[static_cast<std::size_t>(levels)], minCount(levels));
  std::vector<double> ncc(static_cast<std::size_t>(coarse_max_lag + 1));
  std::int64_t best = -1;
  for (std::int64_t lag = 0; lag <= coarse_max_lag; ++lag) {
    ncc[static_cast<std::size_t>(lag)] = coarse.at(lag);
    if (!std::isnan(ncc[static_cast<std::size_t>(lag)]) &&
        (best < 0 || ncc[static_cast<std::size_t>(lag)] > ncc[static_cast<std::size_t>(best)])) {
      best = lag;
    }
  }
  if (best < 0) {
    result.reason = "overlap too short: no offset in the search range overlaps the streams by at least " +
                    seconds(settings.min_overlap_s);
    return result;
  }
  const double best_ncc = ncc[static_cast<std::size_t>(best)];
  if (best == 0 || best == coarse_max_lag) {
    result.reason = "peak at the edge of the search range (offset " + seconds(static_cast<double>(best) * coarse_h) +
                    " from min_s): the true offset may lie outside it";
    return result;
  }
  if (best_ncc < settings.min_correlation) {
    std::ostringstream o;
    o << "correlation too low: best normalised correlation " << best_ncc << " < min_correlation "
      << settings.min_correlation;
    result.reason = o.str();
    return result;
  }
  // The peak's region: the lags around it whose correlation stays within the margin of the best.
  // Any lag outside it that also comes within the margin belongs to a separate peak (a dip below
  // best - margin lies between them), so tau is ambiguous. Noise wiggles on the main lobe stay
  // inside the region.
  const double floor_value = best_ncc - settings.min_peak_margin;
  std::int64_t lo = best, hi = best;
  auto value = [&](std::int64_t lag) { return ncc[static_cast<std::size_t>(lag)]; };
  while (lo > 0 && !std::isnan(value(lo - 1)) && value(lo - 1) > floor_value) --lo;
  while (hi < coarse_max_lag && !std::isnan(value(hi + 1)) && value(hi + 1) > floor_value) ++hi;
  std::int64_t rival = -1;
  for (std::int64_t lag = 0; lag <= coarse_max_lag; ++lag) {
    if ((lag < lo || lag > hi) && !std::isnan(value(lag)) && (rival < 0 || value(lag) > value(rival))) rival = lag;
  }
  if (rival >= 0 && value(rival) > floor_value) {
    std::ostringstream o;
    o << "peak ambiguous: a separate peak " << seconds(static_cast<double>(rival - best) * coarse_h)
      << " from the best has correlation " << value(rival) << " vs " << best_ncc << " (margin < "
      << settings.min_peak_margin << "; periodic motion?)";
    result.reason = o.str();
    return result;
  }

  // Refinement level by level around the doubled peak.
  double best_value = best_ncc;
  for (int level = levels - 1; level >= 0; --level) {
    const std::int64_t max_lag = settings.max_lag >> level;
    const Correlator fine(xs[static_cast<std::size_t>(level)], ys[static_cast<std::size_t>(level)], minCount(level));
    const std::int64_t centre = 2 * best;
    std::int64_t next = -1;
    double next_value = 0.0;
    for (std::int64_t lag = std::max<std::int64_t>(0, centre - kRefineHalfWidth);
         lag <= std::min(max_lag, centre + kRefineHalfWidth); ++lag) {
      const double v = fine.at(lag);
      if (!std::isnan(v) && (next < 0 || v > next_value)) {
        next = lag;
        next_value = v;
      }
    }
    if (next < 0) {
      result.reason = "overlap too short at the finer levels of the search";
      return result;
    }
    best = next;
    best_value = next_value;
  }

  // Sub-sample peak: vertex of the parabola through the peak and its neighbours.
  const Correlator finest(xs[0], ys[0], minCount(0));
  const double left = finest.at(best - 1), right = finest.at(best + 1);
  double offset = 0.0;
  if (!std::isnan(left) && !std::isnan(right)) {
    const double curvature = left - 2.0 * best_value + right;
    if (curvature < 0.0) offset = std::clamp(0.5 * (left - right) / curvature, -0.5, 0.5);
  }
  result.ok = true;
  result.lag = static_cast<double>(best) + offset;
  result.correlation = best_value;
  return result;
}

}  // namespace obscal::detail
