// Discrete propagation of the nominal IMU kinematics (docs/derivations.md (D14) without noise, (D15)).
//
// Contract
//   Continuous model:  C_dot = C (u_omega - b_gyro)^x,  v_dot = C (u_acc - b_accel) + g_a,  r_dot = v,
//   biases constant (their random walk is noise, D14).
//   Inputs are held constant over each sample interval (zero-order hold): the sample stamped t_k
//   drives [t_k, t_{k+1}); the last sample only marks the end time. For such inputs the propagation
//   is EXACT (no integration error), with omega = u_omega - b_gyro, a = u_acc - b_accel, h = dt:
//     C(h) = C Exp(omega h)
//     v(h) = v + g h   + C h   Gamma1(omega h) a,      Gamma1 = J_l (SO(3) left Jacobian)
//     r(h) = r + v h + g h^2/2 + C h^2 Gamma2(omega h) a,  Gamma2(phi) = sum_n (phi^x)^n / (n+2)!
//   (Gamma_k are the integrals int_0^1 ... Exp(s phi) of the body-frame rotation; see docs/stm.md and D15.)
//   Why exact rather than Euler/midpoint: the state transition matrices of imu_state_transition.h
//   are the exact Jacobians of this map, so the nonlinear-simulation tests are limited by
//   round-off only, and the propagation adds no error of its own on top of the ZOH input model.
//
// Errors: InvalidArgument for dt < 0, non-finite input, fewer than two samples, or stamps that do
//   not strictly increase (the message names the index).
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "obscal/core/time.h"
#include "obscal/stm/imu_state.h"

namespace obscal {

// The nominal trajectory produced by propagateImu and consumed by imuStateTransitions.
//   t_ns[k], states[k] for k = 0..N (N >= 1); samples[k] (k = 0..N-1) is the input over
//   [t_ns[k], t_ns[k+1]) and states[k+1] = propagateImuState(states[k], samples[k], dt_k, g_a).
struct ImuNominalTrajectory {
  Eigen::Vector3d g_a = standardGravity();
  std::vector<Timestamp> t_ns;
  std::vector<ImuState> states;
  std::vector<ImuSample> samples;

  // Throws InvalidArgument unless the sizes above hold and the stamps strictly increase.
  void validate() const;
  // Duration of interval k in seconds.
  double intervalDuration(std::size_t k) const { return toSeconds(t_ns[k + 1] - t_ns[k]); }
};

// One exact step of length dt_s >= 0 (also used for a state part-way through an interval).
ImuState propagateImuState(const ImuState& x, const ImuSample& u, double dt_s,
                           const Eigen::Vector3d& g_a = standardGravity());

// Propagates x0 (at samples.front().t_ns) through every sample interval.
ImuNominalTrajectory propagateImu(const ImuState& x0, const std::vector<StampedImuSample>& samples,
                                  const Eigen::Vector3d& g_a = standardGravity());

// Gamma2(phi) = sum_{n>=0} (phi^x)^n / (n+2)! = int_0^1 (1 - s) Exp(s phi) ds
//             = I/2 + (t - sin t)/t^3 phi^x + (t^2/2 + cos t - 1)/t^4 (phi^x)^2,  t = |phi|.
Eigen::Matrix3d so3Gamma2(const Eigen::Vector3d& phi);

}  // namespace obscal
