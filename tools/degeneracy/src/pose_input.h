// The pose input of obscal_degeneracy: a trajectory file (TUM, EuRoC CSV, hand-eye CSV) or a pose
// topic of a ROS 1 bag, read by the input layer obscal_calibrate uses (io/stream_input.h: the same
// validation, messages and source names, "bag [topic]"), turned into MotionSamples with the
// trajectory's finite-difference body velocities (core/trajectory.h), keeping every `stride`-th pose.
//
// Errors: io::InputError from the input layer (naming file, line or topic); InvalidArgument for a
// stride < 1, fewer than two poses, or a bag requested in a build without ROS.
#pragma once

#include <string>
#include <vector>

#include "obscal/observability/motion_sample.h"

namespace obscal::degeneracy {

struct PoseInput {
  std::string trajectory_path;  // a trajectory file, or empty
  std::string format = "auto";  // auto | tum | euroc | hand-eye
  std::string bag_path;         // a bag, or empty
  std::string topic;
  std::string parent_frame;  // for tf2_msgs/TFMessage topics
  std::string child_frame;
  int stride = 1;
};

struct LoadedPoses {
  std::vector<MotionSample> samples;
  std::string source;
  std::string format;
};

LoadedPoses loadPoses(const PoseInput& input);

}  // namespace obscal::degeneracy
