// Small statistics helpers of the benchmark: order statistics and chi-square quantiles.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

namespace obscal::bench {

// The q-quantile (0..1) by linear interpolation between order statistics; 0 for no data.
inline double quantile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const double position = q * static_cast<double>(values.size() - 1);
  const std::size_t below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(values.size() - 1, below + 1);
  const double w = position - static_cast<double>(below);
  return (1.0 - w) * values[below] + w * values[above];
}

inline double mean(const std::vector<double>& values) {
  if (values.empty()) return 0.0;
  double sum = 0.0;
  for (double v : values) sum += v;
  return sum / static_cast<double>(values.size());
}

// Quantile of the chi-square distribution with `dof` degrees of freedom for the standard-normal
// quantile z (Wilson-Hilferty): relative error below 1e-3 from 7 degrees of freedom on, which is
// far below the Monte Carlo scatter the bounds are compared with.
inline double chiSquareQuantile(double dof, double z) {
  const double a = 2.0 / (9.0 * dof);
  return dof * std::pow(1.0 - a + z * std::sqrt(a), 3);
}

constexpr double kZ975 = 1.959963984540054;  // two-sided 95 %: z of 0.975

}  // namespace obscal::bench
