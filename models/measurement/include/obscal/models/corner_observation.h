// One detected corner of a calibration target in an image: the corner's id in the target
// (CalibrationTarget's ids, Kalibr's point indices) and the pixel where it was seen.
//
// Contract: a plain value; whoever consumes a list of them (the reprojection cost, the target pose)
// checks it with validateCornerObservations and the ids against its target.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace obscal {

struct CornerObservation {
  int id = 0;                                        // CalibrationTarget::corner(id)
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();  // (u, v), pixels, OpenCV's image convention
};

// Throws InvalidArgument, naming `who` and the corner, for an id listed twice or a non-finite pixel.
void validateCornerObservations(const std::vector<CornerObservation>& corners, const char* who);

}  // namespace obscal
