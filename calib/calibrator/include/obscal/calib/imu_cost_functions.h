// The Ceres factor of a preintegrated IMU increment between two keyframes (docs/derivations.md
// (D82)-(D85)), with analytic Jacobians.
//
// Parameter blocks (memory layout as core/ceres_manifolds.h and cost_functions.h):
//   0 T_ab_i  7 doubles (q_xyzw, r_ba_a), Se3Manifold: C = Exp(dphi) Cbar, r = dr + Exp(dphi) rbar
//   1 v_ba_a_i  3 doubles, Euclidean (NOT rotated with the pose perturbation)
//   2 bias_i  6 doubles (b_gyro, b_accel), Euclidean
//   3 T_ab_j, 4 v_ba_a_j, 5 bias_j  as 0-2
//   6 gravity tilt delta  2 doubles, Euclidean (rad)
// Gravity: g_a = gravity_magnitude * Exp(B delta) g_ref (D84), B = [e1 e2] two unit axes orthogonal
//   to the unit reference direction g_ref_a given at construction; delta = 0 is gravity along g_ref.
//   e1 = unit(g_ref x e_k) with e_k the world axis least aligned with g_ref, e2 = g_ref x e1.
//
// Residual (15), whitened:
//   rows 0-8:  W e,  e = DX_m [-] DX_p (SE23::minus, split left, D82),  W^T W = covariance()^-1,
//     DX_m = preintegration.correctedDelta(b_g_i, b_a_i)   (first-order bias correction, D81),
//     DX_p = (C_i^T C_j, C_i^T (v_j - v_i - g T), C_i^T (r_j - r_i - v_i T - g T^2/2))   (D78);
//     at the true states with b_i at the linearisation biases, e is exactly the preintegration's own
//     error, so it has covariance() (D80); otherwise up to the second-order error of the correction.
//   rows 9-14: (b_j - b_i) / (rw sqrt(T)) per axis, rw the gyro (rows 9-11) or accelerometer (12-14)
//     random walk and T = duration_s() (D83).
// Jacobians: tangent Jacobians (D85) handed to Ceres as J_tangent * MinusJacobian(x) for the pose
//   blocks (cost_functions.h); test/calib/imu_cost_functions_test.cpp checks all seven against
//   central differences.
//
// Evaluate returns false (Ceres rejects the step) when a parameter is not finite.
// Errors (construction): InvalidArgument for a null preintegration, unless covariance() is positive
//   definite with reciprocal condition >= 1e-14 (needs positive white-noise densities and at least two
//   samples: one excites 6 of the 9 directions, D80), both random walks and the duration are positive,
//   g_ref_a_unit has unit norm (within 1e-6) and the magnitude is positive and finite.
#pragma once

#include <memory>

#include <ceres/sized_cost_function.h>

#include <Eigen/Core>

#include "obscal/stm/imu_preintegration.h"

namespace obscal {

// Standard gravity magnitude, m/s^2 (the default of the cost).
constexpr double kGravityMagnitude = 9.80665;

// The gravity vector of a tilt block (for users of the block), with optional J_g_delta (3x2):
//   g = magnitude Exp(B delta) g_ref,   J_g_delta = -g^x J_l(B delta) B.
// Throws InvalidArgument if g_ref_a_unit is not of unit norm (1e-6) or delta is not finite.
Eigen::Vector3d gravityFromTilt(const Eigen::Vector3d& g_ref_a_unit, const double* delta, double magnitude,
                                Eigen::Matrix<double, 3, 2>* J_g_delta = nullptr);

// The tilt axes B = [e1 e2] of g_ref_a_unit described above (orthonormal, orthogonal to g_ref).
Eigen::Matrix<double, 3, 2> gravityTiltBasis(const Eigen::Vector3d& g_ref_a_unit);

// Parameter blocks: T_ab_i (7, Se3Manifold), v_ba_a_i (3), bias_i (6: b_gyro, b_accel), T_ab_j (7),
// v_ba_a_j (3), bias_j (6), gravity tilt (2, Euclidean).
class ImuPreintegrationCost final : public ceres::SizedCostFunction<15, 7, 3, 6, 7, 3, 6, 2> {
 public:
  ImuPreintegrationCost(std::shared_ptr<const ImuPreintegration> preintegration,
                        const Eigen::Vector3d& g_ref_a_unit, double gravity_magnitude = kGravityMagnitude);
  // residual: (preintegration residual 9, whitened by covariance()) then (b_j - b_i, whitened by the
  // random walk over duration_s(): rw^2 * duration per axis).
  bool Evaluate(const double* const* parameters, double* residuals, double** jacobians) const override;

 private:
  std::shared_ptr<const ImuPreintegration> preintegration_;
  Eigen::Vector3d g_ref_a_;
  double gravity_magnitude_;
  Matrix9d sqrt_information_;                   // W, upper triangular, W^T W = covariance()^-1
  Eigen::Matrix<double, 6, 1> bias_whitening_;  // 1 / (rw sqrt(T)) per axis
};

}  // namespace obscal
