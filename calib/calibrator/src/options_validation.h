// Checks of CalibratorOptions at construction: every level, tolerance and duration positive and
// finite, the search range ordered with the prior offset inside it, a window of at least 4.
#pragma once

#include "obscal/calib/calibrator_options.h"

namespace obscal::detail {

// Throws InvalidArgument naming the first offending field.
void validateOptions(const CalibratorOptions& options);

}  // namespace obscal::detail
