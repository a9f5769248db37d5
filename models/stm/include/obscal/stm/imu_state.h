// The IMU state on SE2(3) x R^6, its samples, and the matrix types of its error state.
//
// Contract
//   ImuState = (X_ab, b_gyro, b_accel) with X_ab = (C_ab, v_ba_a, r_ba_a) in SE2(3) (docs/derivations.md (D13)).
//   Error state (15, docs/conventions.md "IMU error state"), ordering (phi, v, r, b_gyro, b_accel):
//     X = Exp-left perturbation exactly as SE23::plus:  C = Exp(dphi) Cbar, v = dv + Exp(dphi) vbar,
//     r = dr + Exp(dphi) rbar  (D10);  biases additive: b = bbar + db  (D13).
//   plus/minus implement it exactly: xbar.plus(x.minus(xbar)) == x.
//   Noise ordering (12): (w_gyro, w_accel, w_bgyro, w_baccel) as in the columns of L_c (D16).
//   ImuSample holds raw gyro (rad/s) and accelerometer (m/s^2, specific force) readings u_omega, u_acc.
//
// Identities the tests check: plus/minus round trip; minus(self) = 0.
//
// Memory layout: ImuState is an SE23 followed by two Eigen::Vector3d (b_gyro, b_accel).
#pragma once

#include <Eigen/Core>

#include "obscal/core/se23.h"
#include "obscal/core/time.h"

namespace obscal {

// Indices of the blocks of the 15-dim IMU error state and of the 12-dim noise vector.
struct ImuIndex {
  static constexpr int kPhi = 0;
  static constexpr int kVelocity = 3;
  static constexpr int kPosition = 6;
  static constexpr int kBiasGyro = 9;
  static constexpr int kBiasAccel = 12;
  static constexpr int kDof = 15;

  static constexpr int kNoiseGyro = 0;
  static constexpr int kNoiseAccel = 3;
  static constexpr int kNoiseBiasGyro = 6;
  static constexpr int kNoiseBiasAccel = 9;
  static constexpr int kNoiseDof = 12;
};

using ImuErrorVector = Eigen::Matrix<double, 15, 1>;
using ImuNoiseVector = Eigen::Matrix<double, 12, 1>;
using ImuErrorMatrix = Eigen::Matrix<double, 15, 15>;      // F_c, Phi, Q_d
using ImuNoiseJacobian = Eigen::Matrix<double, 15, 12>;    // L_c
using ImuNoiseMatrix = Eigen::Matrix<double, 12, 12>;      // Q_c

// The standard gravity in a z-up world frame: (0, 0, -9.80665) m/s^2.
Eigen::Vector3d standardGravity();

struct ImuState {
  static constexpr int kDof = ImuIndex::kDof;

  SE23 X_ab;
  Eigen::Vector3d b_gyro = Eigen::Vector3d::Zero();
  Eigen::Vector3d b_accel = Eigen::Vector3d::Zero();

  const SO3& C_ab() const { return X_ab.rotation(); }
  const Eigen::Vector3d& v_ba_a() const { return X_ab.velocity(); }
  const Eigen::Vector3d& r_ba_a() const { return X_ab.position(); }

  // Left perturbation on SE2(3) (SE23::plus), additive on the biases.
  ImuState plus(const ImuErrorVector& delta) const;
  // Inverse of plus: (X_ab.minus(xbar.X_ab), b_gyro - xbar.b_gyro, b_accel - xbar.b_accel).
  ImuErrorVector minus(const ImuState& xbar) const;
};

struct ImuSample {
  Eigen::Vector3d gyro = Eigen::Vector3d::Zero();   // u_omega, rad/s, resolved in b
  Eigen::Vector3d accel = Eigen::Vector3d::Zero();  // u_acc, m/s^2 specific force, resolved in b
};

struct StampedImuSample {
  Timestamp t_ns = 0;
  ImuSample sample;
};

}  // namespace obscal
