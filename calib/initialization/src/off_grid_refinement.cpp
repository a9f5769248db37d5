#include "off_grid_refinement.h"

#include <algorithm>
#include <cstdint>

namespace obscal::detail {

// A 3-point parabola on grid lags is biased by a few % of h where the peak is not a parabola
// (0.8 ms at 33 Hz); at h/128 that bias is negligible.
std::optional<LagPoint> refineOffGrid(const SignalStream& b, Timestamp origin, const GridSignal& y, double h,
                                      double window_s, double min_overlap_s, double tau, double lo, double hi) {
  const std::int64_t j_end = y.first + static_cast<std::int64_t>(y.values.size()) - 1;
  auto at = [&](double t) -> std::optional<LagPoint> {
    const GridSignal x = sampleSignal(b, origin, t, h, y.first, j_end, window_s);
    auto p = correlationAt(x, y, 0, h, min_overlap_s);
    if (p) p->lag = t;
    return p;
  };
  auto better = [](const std::optional<LagPoint>& a, const std::optional<LagPoint>& c) {
    return a && (!c || a->ncc > c->ncc);
  };
  std::optional<LagPoint> best = at(tau);
  if (!best) return std::nullopt;
  double d = 0.5 * h;
  std::optional<LagPoint> left, right;
  for (int step = 0; step < 7; ++step, d *= 0.5) {
    left = at(std::max(lo, best->lag - d));
    right = at(std::min(hi, best->lag + d));
    if (better(left, best) && !better(right, left)) {
      best = left;
    } else if (better(right, best)) {
      best = right;
    }
  }
  left = at(std::max(lo, best->lag - d));
  right = at(std::min(hi, best->lag + d));
  if (left && right && best->lag - d >= lo && best->lag + d <= hi) {
    const double curvature = left->ncc - 2.0 * best->ncc + right->ncc;
    if (curvature < 0.0) {
      const double vertex = best->lag + d * std::clamp(0.5 * (left->ncc - right->ncc) / curvature, -1.0, 1.0);
      if (const auto v = at(vertex)) best = v;
    }
  }
  return best;
}

}  // namespace obscal::detail
