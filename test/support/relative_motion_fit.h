// The baseline a user would write in forty lines: a least-squares hand-eye fit of the extrinsic
// from relative motions (issue 10), rotation first, then translation.
//
//   The two trajectories are sampled at the stamps of the sparser one (local T_ob at t_c + tau,
//   global T_ac at t_c, interpolated), and every sample i is paired with the sample j one horizon
//   later for each horizon given (0.5, 1 and 2 s by default). With the increments
//   A = T_ob,i^-1 T_ob,j and B = T_ac,i^-1 T_ac,j, the extrinsic satisfies A T_bc = T_bc B:
//   rotation  C_bc = argmin sum |Log(C_A^T C C_B C^T)|^2, started from the Kabsch alignment of the
//             rotation vectors Log(C_A) = C Log(C_B) and refined by Gauss-Newton with Huber
//             weights (0.01 rad), which keeps a few bad increments from dominating;
//   translation  r_cb_b from (C_A - I) r = C_bc t_B - t_A, linear least squares over all pairs.
// The time offset is not estimated: the caller gives it (the benchmark gives the true one, the
// strongest baseline; on real data 0). No world alignment, no noise model, no covariance.
// Throws InvalidArgument when fewer than 3 pairs exist.
#pragma once

#include <vector>

#include "obscal/core/se3.h"
#include "obscal/core/trajectory.h"

namespace obscal::test {

SE3 relativeMotionFit(const Trajectory& local_T_ob, const Trajectory& global_T_ac, double tau_bc_s,
                      const std::vector<double>& horizons_s = {0.5, 1.0, 2.0});

}  // namespace obscal::test
