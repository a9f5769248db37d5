// Deterministic sampling of group elements and matrices for property tests: each test seeds its own
// engine.
#pragma once

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "obscal/core/se23.h"
#include "obscal/core/se3.h"
#include "obscal/core/so3.h"

namespace obscal::test {

inline Eigen::Vector3d randomUnitVector(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Vector3d v(n(rng), n(rng), n(rng));
  return v.normalized();
}

inline Eigen::VectorXd randomVector(std::mt19937& rng, int size, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  Eigen::VectorXd v(size);
  for (int i = 0; i < size; ++i) v(i) = u(rng);
  return v;
}

// Independent N(0, sigma^2) entries: a generic (full-rank) Jacobian or residual.
inline Eigen::MatrixXd randomGaussianMatrix(std::mt19937& rng, int rows, int cols, double sigma = 1.0) {
  std::normal_distribution<double> n(0.0, sigma);
  Eigen::MatrixXd M(rows, cols);
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < cols; ++j) M(i, j) = n(rng);
  }
  return M;
}

// A tangent vector of group G whose rotation part has the given angle. The other parts are random,
// of size up to 2 for large angles and up to the angle itself for small ones, so that a small
// angle gives an element near the identity.
template <typename G>
typename G::Tangent tangentWithAngle(std::mt19937& rng, double angle) {
  typename G::Tangent xi;
  xi.template head<3>() = angle * randomUnitVector(rng);
  if constexpr (G::kDof > 3) {
    xi.template tail<G::kDof - 3>() = randomVector(rng, G::kDof - 3, std::min(angle, 2.0));
  }
  return xi;
}

// The regimes every group property is checked in.
struct Regime {
  std::string name;
  double angle;
};

inline std::vector<Regime> regimes(std::mt19937& rng) {
  std::uniform_real_distribution<double> random_angle(0.1, 3.0);
  return {{"identity", 0.0},
          {"near identity", 1e-8},
          {"small", 1e-3},
          {"random", random_angle(rng)},
          {"random", random_angle(rng)},
          {"below pi", M_PI - 1e-6},
          {"above pi", M_PI + 1e-6}};
}

}  // namespace obscal::test
