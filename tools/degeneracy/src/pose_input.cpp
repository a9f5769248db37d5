#include "pose_input.h"

#include "obscal/core/errors.h"
#include "obscal/core/trajectory.h"
#include "obscal/io/stream_input.h"

namespace obscal::degeneracy {

LoadedPoses loadPoses(const PoseInput& input) {
  if (input.stride < 1) throw InvalidArgument("--stride must be >= 1, got " + std::to_string(input.stride));
  const io::LoadedStream stream = io::loadStream(
      input.bag_path.empty() ? io::poseFileRequest("pose", input.trajectory_path, input.format)
                             : io::bagTopicRequest("pose", input.bag_path, input.topic, input.parent_frame, input.child_frame));
  LoadedPoses loaded;
  loaded.source = stream.summary.source;
  loaded.format = input.bag_path.empty() ? stream.summary.report.format : "bag";  // docs/degeneracy.md
  std::vector<StampedPose> kept;
  for (std::size_t k = 0; k < stream.poses.size(); k += static_cast<std::size_t>(input.stride)) {
    kept.push_back(stream.poses[k]);
  }
  if (kept.size() < 2) {
    throw InvalidArgument(loaded.source + ": needs at least two poses (after --stride), got " +
                          std::to_string(kept.size()));
  }
  loaded.samples = samplesFromTrajectory(Trajectory(kept));
  return loaded;
}

}  // namespace obscal::degeneracy
