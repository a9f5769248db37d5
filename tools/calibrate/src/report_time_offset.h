// The report's time-offset search section for obscal_calibrate.
//
// The calibrator initialises tau_bc by the normalised cross-correlation of rotation rates (speeds
// for a position sensor, calib/initialization/time_offset.h) and hands the search it ran back in
// CalibrationEstimate::time_offset_search; this turns it into the report's correlation curve (the
// coarse level: NCC against tau, the chosen peak and the runner-up).
#pragma once

#include <optional>
#include <string>

#include "obscal/calib/calibration_result.h"
#include "obscal/report/report_data.h"

namespace obscal::tools {

// The curve of the estimate's search; empty, with `why_not`, when no search ran (--no-initialisation)
// or it produced no curve (refused before correlating).
std::optional<report::CorrelationCurve> timeOffsetCurve(const CalibrationEstimate& estimate,
                                                        std::string& why_not);

}  // namespace obscal::tools
