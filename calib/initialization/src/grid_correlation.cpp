#include "grid_correlation.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace obscal::detail {
namespace {

constexpr double kMinusInfinity = -std::numeric_limits<double>::infinity();

// Lag-k autocorrelation of a centred signal over the pairs present, relative to its variance.
double autocorrelation(const std::vector<double>& v, std::size_t k) {
  double sum = 0.0, sq = 0.0;
  for (std::size_t i = 0; i + k < v.size(); ++i) {
    if (std::isnan(v[i]) || std::isnan(v[i + k])) continue;
    sum += v[i] * v[i + k];
    sq += 0.5 * (v[i] * v[i] + v[i + k] * v[i + k]);
  }
  return sq > 0.0 ? sum / sq : 0.0;
}

}  // namespace

Correlator::Correlator(const GridSignal& x, const GridSignal& y, double spacing_s, double min_overlap_s)
    : x_(x), y_(y), spacing_s_(spacing_s),
      min_count_(std::max<std::int64_t>(2, static_cast<std::int64_t>(std::ceil(min_overlap_s / spacing_s)))) {}

Correlation Correlator::at(std::int64_t lag) const {
  const std::int64_t x_end = x_.first + static_cast<std::int64_t>(x_.values.size());
  const std::int64_t y_end = y_.first + static_cast<std::int64_t>(y_.values.size());
  const std::int64_t j0 = std::max(y_.first, x_.first - lag);
  const std::int64_t j1 = std::min(y_end, x_end - lag);
  if (j1 - j0 < min_count_) return {};
  double sx = 0.0, sy = 0.0, sxx = 0.0, syy = 0.0, sxy = 0.0;
  std::int64_t n = 0;
  const double* xv = x_.values.data() + (j0 + lag - x_.first);
  const double* yv = y_.values.data() + (j0 - y_.first);
  for (std::int64_t k = 0; k < j1 - j0; ++k) {
    const double a = xv[k], b = yv[k];
    if (std::isnan(a) || std::isnan(b)) continue;
    sx += a;
    sy += b;
    sxx += a * a;
    syy += b * b;
    sxy += a * b;
    ++n;
  }
  if (n < min_count_) return {};
  const double dn = static_cast<double>(n);
  const double mx = sx / dn, my = sy / dn;
  const double vx = sxx / dn - mx * mx, vy = syy / dn - my * my;
  if (!(vx > 0.0) || !(vy > 0.0)) return {};
  return {std::clamp((sxy / dn - mx * my) / std::sqrt(vx * vy), -1.0, 1.0), dn * spacing_s_};
}

// Ranking shifts by this rather than by the NCC keeps short overlaps from winning with chance
// correlations.
double evidence(double ncc, double overlap_s) {
  if (std::isnan(ncc) || ncc <= -1.0) return kMinusInfinity;
  return std::atanh(std::min(ncc, 1.0 - 1e-12)) * std::sqrt(overlap_s);
}

double evidence(const Correlation& c) { return c.valid() ? evidence(c.ncc, c.overlap_s) : kMinusInfinity; }

// Noise beyond the first zero of the product would only add noise to the sum, so the sum stops there.
double independenceTime(const GridSignal& x, const GridSignal& y, double h) {
  double sum = 0.0;
  const std::size_t max_k = static_cast<std::size_t>(kMaxCorrelationTime_s / h);
  for (std::size_t k = 1; k <= max_k; ++k) {
    const double product = autocorrelation(x.values, k) * autocorrelation(y.values, k);
    if (!(product > 0.0)) break;
    sum += product;
  }
  return h * (1.0 + 2.0 * sum);
}

}  // namespace obscal::detail
