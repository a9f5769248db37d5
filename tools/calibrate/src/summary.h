// The human-readable summary obscal_calibrate prints at the end.
#pragma once

#include <string>

#include "input_streams.h"
#include "obscal/calib/calibration_result.h"

namespace obscal::tools {

std::string humanSummary(const CalibrationEstimate& estimate, const LoadedInput& input, bool verbose);

}  // namespace obscal::tools
