#include "simulated_data_set.h"

#include <cmath>

#include "extra_topics_bag.h"
#include "file_writers.h"
#include "obscal/simulation/bag_writer.h"
#include "obscal/simulation/tum_writer.h"
#include "process_directory.h"

namespace obscal::test {

simulation::Scenario generalMotionScenario() {
  simulation::Scenario s;
  s.motion_type = simulation::MotionType::kGeneral;
  s.motion.duration_s = 30.0;
  s.seed = 7;
  const Eigen::Vector3d axis = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
  s.extrinsic.T_bc = SE3(SO3::Exp(40.0 * M_PI / 180.0 * axis), Eigen::Vector3d(0.2, -0.1, 0.3));
  s.extrinsic.tau_bc_s = 0.015;
  s.local_pose.noise = {Eigen::Vector3d::Constant(1e-3), Eigen::Vector3d::Constant(1e-3)};
  s.global_pose.noise = {Eigen::Vector3d::Constant(5e-4), Eigen::Vector3d::Constant(5e-4)};
  s.global_position.noise_m = Eigen::Vector3d::Constant(0.02);
  return s;
}

const SimulatedDataSet& generalMotionDataSet() {
  static const SimulatedDataSet set = [] {
    SimulatedDataSet d{generalMotionScenario(), simulation::simulate(generalMotionScenario()), {}, {}, {}, {}, {}, {}, {}, {}};
    const std::string dir = processDirectory() + "general_";
    d.bag = dir + "all_types.bag";
    simulation::writeBag(d.bag, d.scenario, d.data);
    appendExtraTopics(d.bag, d.data.local_poses, d.data.global_positions);
    d.local_tum = dir + "local.tum";
    d.global_tum = dir + "global.tum";
    simulation::writeTum(d.local_tum, d.data.local_poses);
    simulation::writeTum(d.global_tum, d.data.global_poses);
    d.local_euroc = dir + "local.csv";
    d.global_euroc = dir + "global.csv";
    writeEurocCsv(d.local_euroc, d.data.local_poses);
    writeEurocCsv(d.global_euroc, asStampedPoses(d.data.global_poses));
    d.local_hand_eye = dir + "local_hand_eye.csv";
    d.global_hand_eye = dir + "global_hand_eye.csv";
    writeHandEyeCsv(d.local_hand_eye, d.data.local_poses);
    writeHandEyeCsv(d.global_hand_eye, asStampedPoses(d.data.global_poses));
    d.positions = dir + "positions.txt";
    writePositionFile(d.positions, d.data.global_positions);
    return d;
  }();
  return set;
}

}  // namespace obscal::test
