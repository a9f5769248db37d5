// Which global samples can be compared with the local trajectory at a given time offset.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "obscal/core/errors.h"
#include "obscal/core/trajectory.h"

namespace obscal::detail {

// Body time of a global stamp: t_b = t_c + tau_bc (docs/conventions.md).
inline Timestamp bodyTime(Timestamp t_c_ns, double tau_bc_s) { return t_c_ns + fromSeconds(tau_bc_s); }

// Throws InvalidArgument naming `where` if tau_bc_s is not finite.
inline void requireFiniteOffset(double tau_bc_s, const char* where) {
  if (!std::isfinite(tau_bc_s)) throw InvalidArgument(std::string(where) + ": tau_bc_s must be finite");
}

// Indices k of `stamps` whose body time lies inside the local trajectory's span.
inline std::vector<std::size_t> overlappingIndices(const Trajectory& local, const std::vector<Timestamp>& stamps,
                                                   double tau_bc_s) {
  std::vector<std::size_t> indices;
  for (std::size_t k = 0; k < stamps.size(); ++k) {
    if (local.contains(bodyTime(stamps[k], tau_bc_s))) indices.push_back(k);
  }
  return indices;
}

}  // namespace obscal::detail
