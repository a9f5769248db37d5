// Feeds the loaded streams to the calibrator in time order, as a live system would receive them,
// with a progress bar on a terminal.
#pragma once

#include "input_streams.h"
#include "obscal/calib/calibrator.h"

namespace obscal::tools {

void replay(const LoadedInput& input, Calibrator& calibrator, bool show_progress);

}  // namespace obscal::tools
