// Scalar smooth signals with exact first and second derivatives, the building block of the motions.
#pragma once

#include <cmath>
#include <random>
#include <vector>

#include "random.h"

namespace obscal {
namespace simulation {
namespace detail {

struct ScalarDerivatives {
  double value = 0.0;
  double rate = 0.0;   // first derivative
  double accel = 0.0;  // second derivative
};

// f(s) = offset + slope s + sum_i A_i sin(w_i s + p_i).
class SinusoidSum {
 public:
  struct Term {
    double amplitude;
    double angular_frequency;  // rad/s
    double phase;              // rad
  };

  SinusoidSum(double offset, double slope, std::vector<Term> terms)
      : offset_(offset), slope_(slope), terms_(std::move(terms)) {}

  ScalarDerivatives at(double s) const {
    ScalarDerivatives f{offset_ + slope_ * s, slope_, 0.0};
    for (const Term& term : terms_) {
      const double angle = term.angular_frequency * s + term.phase;
      const double w = term.angular_frequency;
      f.value += term.amplitude * std::sin(angle);
      f.rate += term.amplitude * w * std::cos(angle);
      f.accel -= term.amplitude * w * w * std::sin(angle);
    }
    return f;
  }

 private:
  double offset_;
  double slope_;
  std::vector<Term> terms_;
};

// Two sinusoids with periods between 4 and 20 s (slow enough to look like a robot, fast enough
// that a 10-30 s run sees the rate change), summing to at most `amplitude`, random phases.
inline SinusoidSum randomSinusoids(std::mt19937& rng, double amplitude, double offset = 0.0, double slope = 0.0) {
  constexpr double kTwoPi = 6.283185307179586476925286766559;
  std::vector<SinusoidSum::Term> terms;
  for (int i = 0; i < 2; ++i) {
    const double a = 0.5 * amplitude * uniform(rng, 0.6, 1.0);
    const double w = kTwoPi * uniform(rng, 0.05, 0.25);
    const double p = kTwoPi * uniform01(rng);
    terms.push_back({a, w, p});
  }
  return SinusoidSum(offset, slope, std::move(terms));
}

}  // namespace detail
}  // namespace simulation
}  // namespace obscal
