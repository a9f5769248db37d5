// A complete simulated data set: one motion, one sensor c with its extrinsic and time offset, and
// every stream, as obscal_simulate writes it.
//
// Contract
//   simulate(scenario) builds the motion with makeMotion and every stream with sensor_streams.h,
//   seeding stream noise from scenario.seed (the per-stream seed fields of the options are ignored
//   and replaced by it, and so is motion.seed), so one number reproduces the whole data set.
//   Throws InvalidArgument (from the builders) naming the offending option.
#pragma once

#include <cstdint>
#include <vector>

#include "obscal/core/trajectory.h"
#include "obscal/simulation/motion.h"
#include "obscal/simulation/sensor_streams.h"

namespace obscal {
namespace simulation {

// Origin of the local ENU frame a for geodetic output (WGS84).
struct GeodeticOrigin {
  double latitude_deg = 47.3763;
  double longitude_deg = 8.5476;
  double altitude_m = 470.0;
};

struct Scenario {
  MotionType motion_type = MotionType::kGeneral;
  MotionOptions motion;
  SensorExtrinsic extrinsic;
  PoseStreamOptions local_pose;
  PoseStreamOptions global_pose{20.0, PoseNoise(), 1, PoseNoise()};
  PositionStreamOptions global_position;
  ImuStreamOptions imu;
  GeodeticOrigin origin;
  std::uint32_t seed = 1;
};

struct SimulatedData {
  Motion motion;
  std::vector<StampedPose> local_poses;                // T_ab, body time
  std::vector<GlobalPoseSample> global_poses;          // T_ac, c time
  std::vector<GlobalPositionSample> global_positions;  // r_ca_a, c time
  std::vector<ImuSample> imu;                          // body time
};

SimulatedData simulate(const Scenario& scenario);

}  // namespace simulation
}  // namespace obscal
