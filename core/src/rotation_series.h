// Scalar coefficients of the SO(3) series (Exp, left Jacobian and its inverse, the Q block of the
// SE(3)/SE2(3) left Jacobian) with Taylor branches where the closed forms cancel catastrophically.
//
// Each closed form is exact for theta = |phi| > kSeriesThreshold; below it the Taylor series to
// theta^4 is used, whose truncation error (theta^6 terms) is below 1e-15 at the threshold.
#pragma once

#include <cmath>

#include <Eigen/Core>

#include "obscal/core/skew.h"

namespace obscal::detail {

constexpr double kSeriesThreshold = 1e-2;

// sin(t)/t
inline double sinc(double t) {
  const double t2 = t * t;
  return t < kSeriesThreshold ? 1.0 - t2 / 6.0 + t2 * t2 / 120.0 : std::sin(t) / t;
}

// (1 - cos t)/t^2
inline double oneMinusCosOverT2(double t) {
  const double t2 = t * t;
  return t < kSeriesThreshold ? 0.5 - t2 / 24.0 + t2 * t2 / 720.0 : (1.0 - std::cos(t)) / t2;
}

// (t - sin t)/t^3
inline double tMinusSinOverT3(double t) {
  const double t2 = t * t;
  return t < kSeriesThreshold ? 1.0 / 6.0 - t2 / 120.0 + t2 * t2 / 5040.0 : (t - std::sin(t)) / (t2 * t);
}

// (t^2 + 2 cos t - 2)/(2 t^4)
inline double qCoefficient2(double t) {
  const double t2 = t * t;
  return t < kSeriesThreshold ? 1.0 / 24.0 - t2 / 720.0 + t2 * t2 / 40320.0
                              : (t2 + 2.0 * std::cos(t) - 2.0) / (2.0 * t2 * t2);
}

// (2 t - 3 sin t + t cos t)/(2 t^5)
inline double qCoefficient3(double t) {
  const double t2 = t * t;
  return t < kSeriesThreshold ? 1.0 / 120.0 - t2 / 2520.0 + t2 * t2 / 120960.0
                              : (2.0 * t - 3.0 * std::sin(t) + t * std::cos(t)) / (2.0 * t2 * t2 * t);
}

// 1/t^2 - cot(t/2)/(2 t): the phi^x^2 coefficient of J_l^-1. Written with cot(t/2) instead of
// (1 + cos t)/sin t so that it stays accurate near t = pi.
inline double leftJacobianInverseCoefficient(double t) {
  const double t2 = t * t;
  return t < kSeriesThreshold ? 1.0 / 12.0 + t2 / 720.0 + t2 * t2 / 30240.0
                              : 1.0 / t2 - 1.0 / (2.0 * t * std::tan(0.5 * t));
}

// Q(rho, phi): lower-left block of the SE(3) left Jacobian in (phi, rho) ordering
// (Barfoot, State Estimation for Robotics, eq. 7.86b; the SE2(3) Jacobian reuses it per column).
inline Eigen::Matrix3d leftJacobianQ(const Eigen::Vector3d& rho, const Eigen::Vector3d& phi) {
  const double t = phi.norm();
  const Eigen::Matrix3d R = skew(rho);
  const Eigen::Matrix3d P = skew(phi);
  const Eigen::Matrix3d PR = P * R;
  const Eigen::Matrix3d RP = R * P;
  const Eigen::Matrix3d PRP = PR * P;
  return 0.5 * R + tMinusSinOverT3(t) * (PR + RP + PRP) +
         qCoefficient2(t) * (P * PR + RP * P - 3.0 * PRP) + qCoefficient3(t) * (PRP * P + P * PRP);
}

}  // namespace obscal::detail
