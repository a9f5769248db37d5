// The last step of the time-offset search: the peak refined off the grid (used by time_offset.cpp;
// see time_offset.h, "Method").
//
// Contract
//   refineOffGrid(b, origin, y, h, window_s, min_overlap_s, tau, lo, hi): starting from the grid
//   peak tau, the body signal b is resampled at exactly origin + t + j h for the indices of the global
//   grid y and correlated with y (lag 0); each step keeps the best of t - d, t, t + d and halves d,
//   from h/2 down to h/128, then a parabola through the last three gives the vertex when all three lie
//   in [lo, hi] and it curves down. The result (lag = tau_bc in s, its NCC and overlap) stays in
//   [lo, hi]; nullopt when tau itself has too little overlap (correlationAt, lag_search.h).
#pragma once

#include <optional>

#include "lag_search.h"
#include "signal_stream.h"

namespace obscal::detail {

std::optional<LagPoint> refineOffGrid(const SignalStream& b, Timestamp origin, const GridSignal& y, double h,
                                      double window_s, double min_overlap_s, double tau, double lo, double hi);

}  // namespace obscal::detail
