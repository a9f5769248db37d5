// 4-point Gauss-Legendre rule on [0, h], shared by the quadratures of the stm library.
//
// Exact for polynomials of degree <= 7; the integrands here (products of Exp(omega s) with
// polynomials in s) are analytic on each sample interval, so the error is O(h^9) per interval.
#pragma once

#include <array>
#include <cstddef>

namespace obscal::detail {

struct QuadratureNode {
  double s;       // abscissa in [0, h]
  double weight;  // includes the factor h / 2 of the map from [-1, 1]
};

inline std::array<QuadratureNode, 4> gaussLegendre4(double h) {
  constexpr std::array<double, 4> kX = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563,
                                        0.8611363115940526};
  constexpr std::array<double, 4> kW = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461,
                                        0.3478548451374538};
  std::array<QuadratureNode, 4> nodes{};
  for (std::size_t i = 0; i < 4; ++i) nodes[i] = {0.5 * h * (1.0 + kX[i]), 0.5 * h * kW[i]};
  return nodes;
}

}  // namespace obscal::detail
