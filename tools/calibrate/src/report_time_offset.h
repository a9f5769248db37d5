// The report's time-offset search section for obscal_calibrate.
//
// The calibrator initialises tau_bc by the normalised cross-correlation of rotation rates (speeds
// for a position sensor) in calib/initialization/time_offset.h. This runs that same search, with the
// calibrator's search range, on the data the calibrator initialises from (both streams up to
// initialisation_duration_s after the later stream starts; an approximation of its buffer) and turns its result into the report's
// correlation curve. TimeOffsetEstimate does not carry the curve (NCC against tau, runner-up peak)
// yet, so today the section is "not available" and the reason states the search's peak and
// decision; timeOffsetCurve is the one place that converts a TimeOffsetEstimate into a
// report::CorrelationCurve once it does.
#pragma once

#include <optional>
#include <string>

#include "input_streams.h"
#include "obscal/calib/calibrator_options.h"
#include "obscal/initialization/time_offset.h"
#include "obscal/report/report_data.h"

namespace obscal::tools {

// The search as the calibrator runs it (empty with `why_not` under --no-initialisation).
std::optional<TimeOffsetEstimate> searchTimeOffset(const LoadedInput& input, const CalibratorOptions& options,
                                                   std::string& why_not);

// The report's curve from a search result; empty, with `why_not`, while the result has no curve.
std::optional<report::CorrelationCurve> timeOffsetCurve(const TimeOffsetEstimate& search, bool position_sensor,
                                                        std::string& why_not);

}  // namespace obscal::tools
