// State transition matrices Phi(t_k, t_0) of the IMU error state along a nominal trajectory.
//
// Contract
//   For a nominal trajectory from propagateImu (zero-order-hold inputs), Phi(t_k, t_0) is the
//   Jacobian of the final error on the initial one, both through ImuState::plus/minus:
//     x_k(x_0bar [+] dxi_0) [-] x_kbar = Phi(t_k, t_0) dxi_0 + O(|dxi_0|^2).
//   It solves Phi_dot = F_c(t) Phi, Phi(t_0, t_0) = I (docs/derivations.md (D17)), with F_c from
//   imu_error_dynamics.h evaluated on the exact nominal between samples.
//   Identities: Phi(t_0, t_0) = I;  Phi(t_k, t_0) = Phi(t_k, t_j) Phi(t_j, t_0);  the bias rows are
//   [0 I]; the block structure below.
//
// Closed form (docs/derivations.md (D18), with the corrected position row), T = t - t_0, all integrals from t_0:
//   A = int Cbar,  B = int int Cbar,  Q = int int int Cbar,
//   P = int vbar^x Cbar,  R = int int vbar^x Cbar,  S = int rbar^x Cbar;
//   Phi = [ I          0    0  -A                  0  ]
//         [ T g^x      I    0  -g^x B - P         -A  ]
//         [ T^2/2 g^x  T I  I  -g^x Q - R - S     -B  ]    (the source has +S: a sign error, D18)
//         [ 0          0    0   I                  0  ]
//         [ 0          0    0   0                  I  ]
//   The repeated integrals are accumulated interval by interval as single integrals with the
//   Cauchy weights (h - s) and (h - s)^2/2, each by 4-point Gauss-Legendre quadrature on the exact
//   nominal inside the interval (integrands are analytic there, so the quadrature error is ~h^9).
//
// Errors: InvalidArgument if the trajectory is malformed (ImuNominalTrajectory::validate) or
//   substeps < 1.
#pragma once

#include <vector>

#include "obscal/stm/imu_kinematics.h"
#include "obscal/stm/imu_state.h"

namespace obscal {

// The API of the observability analysis: Phi(t_k, t_0) for k = 0..N (element 0 is I), closed form.
std::vector<ImuErrorMatrix> imuStateTransitions(const ImuNominalTrajectory& trajectory);

// The same by integrating Phi_dot = F_c Phi with classic RK4, `substeps` steps per sample interval.
// An independent route used to verify the closed form, and the baseline of stm_bench.
std::vector<ImuErrorMatrix> imuStateTransitionsIntegrated(const ImuNominalTrajectory& trajectory,
                                                          int substeps = 1);

// Closed-form Phi(t + dt_s, t) for one zero-order-hold interval that starts at state x with input u.
ImuErrorMatrix imuIntervalTransition(const ImuState& x, const ImuSample& u, double dt_s,
                                     const Eigen::Vector3d& g_a = standardGravity());

}  // namespace obscal
