// The normalised cross-correlation (NCC, Pearson) of two grid signals at one lag, and the evidence
// that ranks lags by how unlikely their correlation is by chance (used by lag_search.cpp; see
// time_offset.h for the method).
//
// Contract
//   Correlator(x, y, spacing_s, min_overlap_s).at(lag) pairs x[i] with y[i - lag] and correlates the
//     pairs present in both, with those pairs' own means and variances; ncc is NaN (not valid) when
//     fewer than max(2, ceil(min_overlap_s / spacing_s)) pairs are present or a signal is constant
//     over them; overlap_s = pairs x spacing_s. x and y must outlive the Correlator and should be
//     centred (grid_signal.h) so the running sums keep their precision.
//   evidence(ncc, overlap_s) = atanh(min(ncc, 1 - 1e-12)) sqrt(overlap_s) (Fisher's z times the
//     square root of the overlap); -inf for NaN or ncc <= -1, and for an invalid Correlation.
//   independenceTime(x, y, h): seconds per independent sample of the NCC of x and y (Bartlett):
//     h (1 + 2 sum_k rho_x(k) rho_y(k)), k from 1 while the product stays positive, up to
//     kMaxCorrelationTime_s.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>

#include "grid_signal.h"

namespace obscal::detail {

// Autocorrelations are summed up to at most this time in independenceTime.
constexpr double kMaxCorrelationTime_s = 10.0;

struct Correlation {
  double ncc = std::numeric_limits<double>::quiet_NaN();
  double overlap_s = 0.0;
  bool valid() const { return !std::isnan(ncc); }
};

class Correlator {
 public:
  Correlator(const GridSignal& x, const GridSignal& y, double spacing_s, double min_overlap_s);
  Correlation at(std::int64_t lag) const;

 private:
  const GridSignal& x_;
  const GridSignal& y_;
  double spacing_s_;
  std::int64_t min_count_;
};

double evidence(double ncc, double overlap_s);
double evidence(const Correlation& c);

double independenceTime(const GridSignal& x, const GridSignal& y, double h);

}  // namespace obscal::detail
