// Portable random draws for the simulator.
//
// std::uniform_real_distribution and std::normal_distribution are implementation-defined, so the
// same seed could give different files with another standard library. std::mt19937's output
// sequence and std::seed_seq are specified exactly; these helpers build on those alone.
#pragma once

#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <random>

namespace obscal {
namespace simulation {
namespace detail {

inline std::mt19937 makeGenerator(std::uint32_t seed, std::uint32_t stream_tag) {
  std::seed_seq sequence{seed, stream_tag};
  return std::mt19937(sequence);
}

// Uniform in [0, 1) with 32 random bits.
inline double uniform01(std::mt19937& rng) { return static_cast<double>(rng()) * 0x1p-32; }

inline double uniform(std::mt19937& rng, double low, double high) { return low + (high - low) * uniform01(rng); }

// Standard normal by Box-Muller (one value per pair of uniforms; 1 - u keeps the log finite).
inline double standardNormal(std::mt19937& rng) {
  constexpr double kTwoPi = 6.283185307179586476925286766559;
  const double u1 = 1.0 - uniform01(rng);
  const double u2 = uniform01(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(kTwoPi * u2);
}

}  // namespace detail
}  // namespace simulation
}  // namespace obscal
