// Time types.
//
// Timestamps are int64 nanoseconds everywhere inside obscal (no floating-point time in buffers or
// comparisons, so ordering and equality are exact). Durations used in arithmetic (a time offset,
// an integration step) are doubles in seconds. Sign convention of the time offset tau_bc:
// t_b = t_c + tau_bc for the same physical instant (seed eq. 61).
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
inline Timestamp fromSeconds(double t_s) { return static_cast<Timestamp>(std::llround(t_s * 1e9)); }

}  // namespace obscal
