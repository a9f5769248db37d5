// The simulated drift cases of issue 10, shared by the drift Monte Carlo test and calib_bench:
// one fixed general-motion trajectory per case, white pose noise on both streams (the tests'
// levels), and on top of it
//   world    the global sensor's world alignment drifting as a random walk, 0.5 deg and 2 cm per
//            sqrt(min) (stream_drift.h: applyWorldAlignmentDrift);
//   scale    the local odometry's scale drifting by 1 %/min (applyOdometryScaleDrift); the odometry,
//            because scale drift is what monocular VO and SLAM do, while the global sensor is the
//            metric reference (motion capture, GPS) a calibration is run against;
//   white    nothing more: white pose noise on both streams;
//   slow     world's drift at 0.15 deg and 0.6 cm per sqrt(min), near what 60 s of these streams
//            resolve (D100): a walk the whole recording's level fit may take for scatter.
// The calibrator runs with the options a user gets (noise levels estimated from the data, the
// odometry translation frame decided from the data), without the split-half check, which only
// changes trust, not the estimate or its covariance.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "calibration_data.h"
#include "obscal/simulation/stream_drift.h"

namespace obscal::test {

struct DriftCase {
  std::string name;
  CalibrationCase base;  // motion (base.seed), extrinsic, time offset, white noise of both streams
  simulation::WorldAlignmentDrift world;  // its seed is replaced by each run's noise seed
  double odometry_scale_rate_per_s = 0.0;
};

constexpr double kDegree = M_PI / 180.0;
constexpr double kSqrtMinute = 7.745966692414834;  // sqrt(60 s)

inline std::vector<DriftCase> driftCases(double duration_s) {
  CalibrationCase base;
  base.duration_s = duration_s;
  DriftCase world{"world alignment of the global trajectory as a random walk (0.5 deg, 2 cm per sqrt(min))", base, {}, 0.0};
  world.world.rotation_rad_per_sqrt_s = 0.5 * kDegree / kSqrtMinute;
  world.world.position_m_per_sqrt_s = 0.02 / kSqrtMinute;
  const DriftCase scale{"scale drift of the local odometry (1 %/min)", base, {}, 0.01 / 60.0};
  const DriftCase white{"white pose noise on both streams", base, {}, 0.0};
  DriftCase slow{"slow world-alignment random walk (0.15 deg, 0.6 cm per sqrt(min))", base, {}, 0.0};
  slow.world.rotation_rad_per_sqrt_s = 0.15 * kDegree / kSqrtMinute;
  slow.world.position_m_per_sqrt_s = 0.006 / kSqrtMinute;
  return {world, scale, white, slow};
}

// The case's motion (from base.seed, fixed) with noise and drift drawn from noise_seed.
inline simulation::SimulatedData simulateDriftRun(const DriftCase& d, std::uint32_t noise_seed) {
  const CalibrationCase& c = d.base;
  simulation::MotionOptions motion_options;
  motion_options.duration_s = c.duration_s;
  motion_options.seed = c.seed;
  const simulation::Motion motion = simulation::makeMotion(c.motion, motion_options);
  simulation::PoseStreamOptions local;
  local.rate_hz = c.local_rate_hz;
  local.seed = noise_seed;
  local.noise.rotation_rad.setConstant(c.local_rotation_sigma_rad);
  local.noise.position_m.setConstant(c.local_position_sigma_m);
  simulation::PoseStreamOptions global;
  global.rate_hz = c.global_rate_hz;
  global.seed = noise_seed;
  global.noise.rotation_rad.setConstant(c.global_rotation_sigma_rad);
  global.noise.position_m.setConstant(c.global_position_sigma_m);
  simulation::WorldAlignmentDrift world = d.world;
  world.seed = noise_seed;
  return {motion,
          simulation::applyOdometryScaleDrift(simulation::simulateLocalPoses(motion, local), d.odometry_scale_rate_per_s),
          simulation::applyWorldAlignmentDrift(simulation::simulateGlobalPoses(motion, {c.T_bc, c.tau_bc_s}, global), world),
          {},
          {}};
}

// The defaults a user gets: noise from the data, translation frame kAuto, and the split-half
// check, which decides whether the levels of the whole recording replace the initialisation's.
inline CalibratorOptions driftRunOptions() { return CalibratorOptions{}; }

}  // namespace obscal::test
