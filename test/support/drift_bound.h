// The Cramer-Rao bound of the calibration (dphi_bc, dr_cb_b, dtau) under the true noise and drift
// of a drift case (drift_cases.h): the physical limit the calibrator's RMSE is measured against.
//
// Model (the simulator's, linearised at the truth; the data the calibrator uses):
//   unknowns  the body pose T_ab,k at every keyframe (one per global sample, at its true body time
//             t_c + tau), the odometry frame T_oa, the calibration (C_bc, r_cb_b, tau); with world
//             drift the alignment W_k of every global sample but the first (W_0 = identity fixes
//             the gauge); with scale drift the odometry's initial scale s_0 and rate kappa (a user
//             knows neither).
//   local     the odometry pose at each keyframe, T_ob,k = T_oa T_ab,k with its position scaled as
//             the simulator does, r_ob,k = T_oa(r_ab,k) + C_oa ((s_0 - 1) g_k + kappa h_k),
//             g_k = r_ab,k - r_ab(t_0), h_k = sum_i (t_i - t_0)(r_ab,i+1 - r_ab,i) over the 100 Hz
//             samples before t_k (true positions); white noise (dphi, dr) of the case's sigmas.
//   global    T_ac,k = W_k T_ab,k Exp(xi_k dtau) T_bc, xi_k the true body twist (the first-order
//             time shift the calibrator uses); white noise (dphi, dr) of the case's sigmas.
//   drift     W_k = (Exp(a_k) R_k-1, p_k-1 + b_k): the random-walk factors (a_k, b_k) ~ N(0, q^2 dt),
//             linearised at W = identity (the drift stays below a degree).
//   Each measurement's error is its noise itself, (Log(C_meas C_pred^T), r_meas - r_pred), so the
//   Fisher information is sum J^T Sigma^-1 J with J the error's Jacobian at the truth (central
//   differences, exact for these smooth functions to ~1e-8). The drift states are random with a
//   Gaussian prior: for this linear Gaussian model, eliminating them (and every other unknown but
//   the calibration) by the Schur complement gives exactly the Fisher information of the marginal
//   likelihood p(data | calibration), whose inverse is the bound.
// As for the calibrator, only the local poses at keyframe times count; the 100 Hz samples between
// keyframes enter the twist, an input here.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "drift_cases.h"

namespace obscal::test {

using Matrix7d = Eigen::Matrix<double, 7, 7>;

// `global_stamps`: the run's global samples (only their stamps are used).
Matrix7d driftCramerRaoBound(const DriftCase& d, const simulation::Motion& motion,
                             const std::vector<simulation::GlobalPoseSample>& global_stamps);

}  // namespace obscal::test
