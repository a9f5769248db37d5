// The report's display units per calibration block: rotation in deg, translation in cm, time offset
// in ms (SI values are multiplied by displayScale). Shared by every tool that shows a block.
#pragma once

#include <string>

#include "obscal/observability/parameters.h"  // CalibrationBlock

namespace obscal::report {

std::string displayUnit(CalibrationBlock block);
double displayScale(CalibrationBlock block);

}  // namespace obscal::report
