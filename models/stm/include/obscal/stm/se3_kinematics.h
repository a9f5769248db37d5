// SE(3) kinematics driven by body velocity (docs/derivations.md (D20)), and the STM of constant extrinsics.
//
// Contract
//   Model: C_ab_dot = C_ab (omega_ba_b + w1)^x,  r_ba_a_dot = C_ab (v_ba_b + w2),
//   i.e. T_dot = T varpi^ with the body twist varpi = (omega_ba_b, v_ba_b).
//   Propagation with the twist held constant over dt is exact: T(dt) = T Exp((omega dt, v dt)).
//   Error: the project's split left perturbation (SE3::plus), tangent (phi, r).
//   Linearised error dynamics: F_c = 0,  L_c = [[Cbar, 0], [rbar^x Cbar, Cbar]].
//   Because T = dT Tbar and both sides are right-multiplied by the same increment, dT is constant
//   exactly: the STM is the identity, for any perturbation size.
//   Constant extrinsics T_bc (and any constant parameter) also have the identity STM.
//
// Errors: InvalidArgument for dt < 0 or a non-finite twist.
#pragma once

#include <Eigen/Core>

#include "obscal/core/body_twist.h"
#include "obscal/core/se3.h"

namespace obscal {


SE3 propagateSe3(const SE3& T_ab, const BodyTwist& twist, double dt_s);

// F_c (6x6, zero) and L_c (6x6; noise ordering (w1, w2)) at the nominal pose. Both optional.
void se3ErrorDynamics(const SE3& T_ab, SE3::Jacobian* d_xidot_d_xi, SE3::Jacobian* d_xidot_d_w);

// Phi(t, t_0) of the left-perturbed SE(3) error: identity (D20).
SE3::Jacobian se3StateTransition();

// Phi of a constant extrinsic T_bc under its left perturbation: identity (D20).
SE3::Jacobian extrinsicStateTransition();

}  // namespace obscal
