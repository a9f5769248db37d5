#include "obscal/simulation/scenario.h"

namespace obscal {
namespace simulation {

SimulatedData simulate(const Scenario& scenario) {
  MotionOptions motion_options = scenario.motion;
  motion_options.seed = scenario.seed;
  PoseStreamOptions local_pose = scenario.local_pose;
  PoseStreamOptions global_pose = scenario.global_pose;
  PositionStreamOptions global_position = scenario.global_position;
  ImuStreamOptions imu = scenario.imu;
  local_pose.seed = global_pose.seed = global_position.seed = imu.seed = scenario.seed;

  const Motion motion = makeMotion(scenario.motion_type, motion_options);
  return SimulatedData{motion, simulateLocalPoses(motion, local_pose),
                       simulateGlobalPoses(motion, scenario.extrinsic, global_pose),
                       simulateGlobalPositions(motion, scenario.extrinsic, global_position),
                       simulateImu(motion, imu)};
}

}  // namespace simulation
}  // namespace obscal
