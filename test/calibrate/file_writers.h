// Trajectory files in the formats obscal_calibrate reads besides TUM (which the simulator writes):
// EuRoC CSV, hand-eye CSV and a position file, each with full double precision.
#pragma once

#include <string>
#include <vector>

#include "obscal/core/trajectory.h"
#include "obscal/simulation/sensor_streams.h"

namespace obscal::test {

// `t[ns],px,py,pz,qw,qx,qy,qz` with a EuRoC header line.
void writeEurocCsv(const std::string& path, const std::vector<StampedPose>& poses);
// `t,x,y,z,qx,qy,qz,qw`, t in seconds.
void writeHandEyeCsv(const std::string& path, const std::vector<StampedPose>& poses);
// Global pose samples (c time) as plain stamped poses, for the writers above.
std::vector<StampedPose> asStampedPoses(const std::vector<simulation::GlobalPoseSample>& samples);
// `t x y z`, t in seconds: the whitespace position format.
void writePositionFile(const std::string& path, const std::vector<simulation::GlobalPositionSample>& positions);

}  // namespace obscal::test
