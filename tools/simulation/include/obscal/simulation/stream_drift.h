// Slow drift of one simulated stream against the truth (issue 10): the global sensor's world
// alignment wandering as a random walk, and the local odometry's scale drifting. Applied to
// streams from sensor_streams.h, so that any case of the tests and benchmarks can be made to drift.
//
// Contract
//   Both functions validate their arguments (throw InvalidArgument naming the field: the world
//   drift's rates finite and >= 0, the scale rate finite, stamps strictly increasing) and return as many samples as given, with
//   the same stamps. With zero rates the samples come back unchanged (no draws).
//   Noise already on the samples drifts with them; for isotropic white pose noise (equal sigma on
//   the three axes, as the tests and benchmarks use) the world-alignment result has exactly the
//   distribution of drifting first and adding the noise afterwards; under scale drift the noise's
//   increments are scaled too, a relative change of the noise of the scale error (< 1 % here).
//   Random draws come from std::mt19937 seeded with std::seed_seq{seed, stream tag} (random.h), so a
//   seed reproduces the drift bit for bit and is independent of the streams' own noise.
//
// World-alignment drift (a global pose sensor whose world slowly turns and shifts against the
// odometry's, e.g. a VIO or SLAM map drifting, or a ground truth re-anchored):
//   T'_ac(t_k) = W_k T_ac(t_k), W_k = (R_k, p_k) acting as x -> R_k x + p_k, W_0 = identity at the
//   first sample, and per interval dt = t_k - t_{k-1} between consecutive samples
//     R_k = Exp(dphi_k) R_{k-1},  p_k = p_{k-1} + dp_k,
//   dphi_k, dp_k zero-mean Gaussian, per-axis standard deviations rotation * sqrt(dt) and
//   position * sqrt(dt), resolved in the drifting world. A rotation of the world about its origin
//   also moves positions far from it (by dphi x r).
//
// Odometry scale drift (monocular VO or SLAM whose map scale changes over time):
//   the translation increment between consecutive poses, resolved in the odometry frame, is scaled
//   by s_i = 1 + scale_rate_per_s * (t_i - t_0) at the start t_i of the increment, and the
//   increments are chained from the first pose (which is unchanged); rotations are unchanged. The
//   scale at the start is 1: a metric odometry whose scale drifts, not an unknown scale.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "obscal/core/se3.h"
#include "obscal/core/trajectory.h"
#include "obscal/simulation/sensor_streams.h"

namespace obscal {
namespace simulation {

struct WorldAlignmentDrift {
  double rotation_rad_per_sqrt_s = 0.0;  // per axis
  double position_m_per_sqrt_s = 0.0;    // per axis
  std::uint32_t seed = 1;
};

// The global poses T_ac with the drifting alignment applied; `alignments`, if given, receives W_k.
std::vector<GlobalPoseSample> applyWorldAlignmentDrift(const std::vector<GlobalPoseSample>& samples,
                                                       const WorldAlignmentDrift& drift,
                                                       std::vector<SE3>* alignments = nullptr);

// The odometry poses T_ob with their translation increments scaled as above.
std::vector<StampedPose> applyOdometryScaleDrift(const std::vector<StampedPose>& poses, double scale_rate_per_s);

}  // namespace simulation
}  // namespace obscal
