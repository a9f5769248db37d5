// One simulated data set with a known truth, written once per test process in every input form
// obscal_calibrate reads: a bag with every supported message type and the trajectory files.
#pragma once

#include <string>

#include "obscal/simulation/scenario.h"

namespace obscal::test {

struct SimulatedDataSet {
  simulation::Scenario scenario;  // the truth: scenario.extrinsic
  simulation::SimulatedData data;
  // Topics: the simulator's (/odom Odometry, /global/pose PoseStamped, /gps/fix NavSatFix, /imu Imu)
  // and ExtraTopics' (extra_topics_bag.h).
  std::string bag;
  std::string local_tum, global_tum;
  std::string local_euroc, global_euroc;
  std::string local_hand_eye, global_hand_eye;
  std::string positions;  // the GPS stream as 't x y z'
};

// General motion for 30 s: long enough that every parameter is determined well inside the trust
// tolerances, short enough to keep the suite fast. A non-trivial truth: 40 deg about a tilted axis,
// a lever arm on every axis, 15 ms time offset. Noise as obscal_simulate's defaults.
simulation::Scenario generalMotionScenario();

const SimulatedDataSet& generalMotionDataSet();

}  // namespace obscal::test
