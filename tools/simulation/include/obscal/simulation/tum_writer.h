// TUM trajectory files: one pose per line, "t x y z qx qy qz qw".
//
// Format: t in seconds with exactly 9 decimals (printed from the integer nanoseconds, so it is
// exact), position in metres and a Hamilton unit quaternion stored x y z w, the pose of the moving
// frame in the fixed one (T_ab for local poses, T_ac for global poses); numbers as the shortest
// text that reads back as the same double. No header line. Written atomically
// (atomic_file.h); throws obscal::Error if the file cannot be written.
#pragma once

#include <string>
#include <vector>

#include "obscal/core/trajectory.h"
#include "obscal/simulation/sensor_streams.h"

namespace obscal {
namespace simulation {

// One TUM line (without newline) for the pose at t_ns.
std::string formatTumLine(Timestamp t_ns, const SE3& T);

void writeTum(const std::string& path, const std::vector<StampedPose>& poses);
void writeTum(const std::string& path, const std::vector<GlobalPoseSample>& poses);

}  // namespace simulation
}  // namespace obscal
