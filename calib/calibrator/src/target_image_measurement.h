// One image of a calibration target as a global measurement of the calibrator (pose_residuals
// kTargetCorners): its corners, and the camera pose in the target frame found from them
// (estimateTargetPose, docs/derivations.md (D111)), which only initialises.
//
// Contract: returns the measurement, or std::nullopt with `*refusal` saying why (no pose from the
// corners; an unknown or repeated corner id, a non-finite pixel). Never throws for bad corners.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "obscal/calib/calibrator_options.h"
#include "obscal/calib/measurement_log.h"
#include "obscal/models/corner_observation.h"

namespace obscal::detail {

std::optional<GlobalMeasurement> targetImageMeasurement(Timestamp t_c_ns, const std::vector<CornerObservation>& corners,
                                                        const TargetCamera& setup, std::string* refusal);

}  // namespace obscal::detail
