#include "pose_input.h"

#include "obscal/core/errors.h"
#include "obscal/core/trajectory.h"
#include "obscal/io/pose_files.h"
#ifdef OBSCAL_DEGENERACY_WITH_ROS
#include "obscal/io/bag_reader.h"
#endif

namespace obscal::degeneracy {

LoadedPoses loadPoses(const PoseInput& input) {
  if (input.stride < 1) throw InvalidArgument("--stride must be >= 1, got " + std::to_string(input.stride));
  LoadedPoses loaded;
  std::vector<StampedPose> poses;
  if (!input.bag_path.empty()) {
#ifdef OBSCAL_DEGENERACY_WITH_ROS
    io::BagReadOptions options;
    options.parent_frame = input.parent_frame;
    options.child_frame = input.child_frame;
    poses = io::posesOf(io::readBagPoses(input.bag_path, input.topic, options));
    loaded.source = input.bag_path + " " + input.topic;
    loaded.format = "bag";
#else
    throw InvalidArgument("this obscal_degeneracy was built without ROS: it cannot read bags");
#endif
  } else {
    io::ReadReport report;
    poses = io::readPoseFile(input.trajectory_path, io::parsePoseFileFormat(input.format), io::ReadOptions(), &report);
    loaded.source = input.trajectory_path;
    loaded.format = report.format;
  }
  std::vector<StampedPose> kept;
  for (std::size_t k = 0; k < poses.size(); k += static_cast<std::size_t>(input.stride)) kept.push_back(poses[k]);
  if (kept.size() < 2) {
    throw InvalidArgument(loaded.source + ": needs at least two poses (after --stride), got " +
                          std::to_string(kept.size()));
  }
  loaded.samples = samplesFromTrajectory(Trajectory(kept));
  return loaded;
}

}  // namespace obscal::degeneracy
