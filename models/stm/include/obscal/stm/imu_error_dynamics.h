// Continuous linearised error dynamics of the IMU kinematics (docs/derivations.md (D16)):
//   d/dt dxi = F_c dxi + L_c w,  dxi = (phi, v, r, b_gyro, b_accel),  w = (w_g, w_a, w_bg, w_ba).
//
// Contract (with Cbar, vbar, rbar of the nominal state; g = g_a):
//   F_c = [ 0    0  0  -Cbar          0     ]      L_c = [ -Cbar         0     0  0 ]
//         [ g^x  0  0  -vbar^x Cbar  -Cbar  ]            [ -vbar^x Cbar -Cbar  0  0 ]
//         [ 0    I  0  -rbar^x Cbar   0     ]            [ -rbar^x Cbar  0     0  0 ]
//         [ 0    0  0   0             0     ]            [  0            0     I  0 ]
//         [ 0    0  0   0             0     ]            [  0            0     0  I ]
//   Two entries deliberately differ from the source derivation (docs/derivations.md (D16)): the
//   position row has -rbar^x Cbar (the source: +rbar^x Cbar), and the velocity row of L_c has -Cbar
//   under w_accel (the source: under w_baccel). F_c does not depend on the IMU readings: the left-invariant error on
//   SE2(3) removes omega and a from it.
//   Both outputs are optional; each is the derivative of dxi_dot taken through ImuState::plus.
#pragma once

#include <Eigen/Core>

#include "obscal/stm/imu_state.h"

namespace obscal {

// d_xidot_d_xi = F_c, d_xidot_d_w = L_c at the nominal state x.
void imuErrorDynamics(const ImuState& x, const Eigen::Vector3d& g_a, ImuErrorMatrix* d_xidot_d_xi,
                      ImuNoiseJacobian* d_xidot_d_w = nullptr);

}  // namespace obscal
