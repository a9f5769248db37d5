// Overflow-free arithmetic on int64 nanosecond stamps for the time-offset search: stamps may lie
// anywhere in the int64 range (up to about 9.2e9 s) and search bounds may be any finite double, so
// plain `a - b` or `t + fromSeconds(s)` can overflow (undefined behaviour) where the search only
// needs a value that is later clamped into a stream's span.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>

#include "obscal/core/time.h"

namespace obscal::detail {

// a - b in seconds, exact to the nanosecond whenever the difference fits in int64 (always for two
// stamps of the same sign), otherwise computed in long double.
inline double secondsBetween(Timestamp a, Timestamp b) {
  Timestamp difference = 0;
  if (!__builtin_sub_overflow(a, b, &difference)) return toSeconds(difference);
  return static_cast<double>((static_cast<long double>(a) - static_cast<long double>(b)) * 1e-9L);
}

// t + s seconds, rounded to the nanosecond and saturated to the int64 range. s must not be NaN.
inline Timestamp addSeconds(Timestamp t, double s) {
  constexpr Timestamp kMax = std::numeric_limits<Timestamp>::max();
  constexpr Timestamp kMin = std::numeric_limits<Timestamp>::min();
  const long double sum = static_cast<long double>(t) + std::round(static_cast<long double>(s) * 1e9L);
  if (sum >= static_cast<long double>(kMax)) return kMax;
  if (sum <= static_cast<long double>(kMin)) return kMin;
  return static_cast<Timestamp>(sum);
}

}  // namespace obscal::detail
