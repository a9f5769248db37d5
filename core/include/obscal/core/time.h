// Time types.
//
// Timestamps are int64 nanoseconds everywhere inside obscal (no floating-point time in buffers or
// comparisons, so ordering and equality are exact). Durations used in arithmetic (a time offset,
// an integration step) are doubles in seconds. Sign convention of the time offset tau_bc:
// t_b = t_c + tau_bc for the same physical instant (docs/derivations.md (D2)).
#pragma once

#include <cmath>
#include <cstdint>

namespace obscal {

using Timestamp = std::int64_t;  // nanoseconds

constexpr std::int64_t kNanosecondsPerSecond = 1'000'000'000;

inline double toSeconds(Timestamp t_ns) { return static_cast<double>(t_ns) * 1e-9; }

// Rounds to the nearest nanosecond. Exact for the durations and epochs that occur in practice
// (a double holds integers up to 2^53 ns ~ 104 days exactly; beyond that, the seconds value itself
// carries less than nanosecond precision).
// Values outside the int64 range (or non-finite) saturate to the nearest representable stamp
// rather than overflowing; callers that must refuse such values check isPlausibleStamp first.
inline Timestamp fromSeconds(double t_s) {
  constexpr double kLimit = 9.2e18;  // below INT64_MAX (9.223e18) with margin for rounding
  const double ns = t_s * 1e9;
  if (std::isnan(ns)) return 0;
  if (ns >= kLimit) return static_cast<Timestamp>(kLimit);
  if (ns <= -kLimit) return -static_cast<Timestamp>(kLimit);
  return static_cast<Timestamp>(std::llround(ns));
}

// The largest stamp magnitude obscal accepts from input: 4.3e9 s (beyond ROS' uint32 seconds). Any
// difference of two plausible stamps (8.6e9 s < 9.2e9 s), and any plausible stamp plus a time
// offset of up to ten years, fits in int64 nanoseconds, so such arithmetic cannot overflow.
constexpr Timestamp kMaxPlausibleStampNs = 4'300'000'000LL * kNanosecondsPerSecond;
inline bool isPlausibleStamp(Timestamp t_ns) { return t_ns >= -kMaxPlausibleStampNs && t_ns <= kMaxPlausibleStampNs; }

// a + b and a - b, saturated to the int64 range instead of overflowing.
inline Timestamp saturatingAdd(Timestamp a, Timestamp b) {
  Timestamp out = 0;
  if (__builtin_add_overflow(a, b, &out)) return b > 0 ? INT64_MAX : INT64_MIN;
  return out;
}
inline Timestamp saturatingSub(Timestamp a, Timestamp b) {
  Timestamp out = 0;
  if (__builtin_sub_overflow(a, b, &out)) return b < 0 ? INT64_MAX : INT64_MIN;
  return out;
}

}  // namespace obscal
