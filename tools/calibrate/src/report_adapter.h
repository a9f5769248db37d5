// obscal_calibrate's report: fills report::ReportData (tools/report) from the loaded streams, the
// estimate and the split-half check, and writes it (--report FILE.html).
//
// Sections: parameters (report/estimate_report.h), aligned trajectories and residuals
// (report_alignment.h), time-offset search (report_time_offset.h), observability over the
// recording (report_observability.h), the split-half consistency check (its halves and the whole,
// with their covariances; "not available" when it was skipped), and the input summary (counts,
// rejections, rates and gaps of each stream, the calibrator's counts). Times are seconds from the
// first global sample.
#pragma once

#include <string>

#include "obscal/calib/calibration_result.h"
#include "input_streams.h"
#include "obscal/calib/calibration_result.h"
#include "obscal/calib/calibrator_options.h"
#include "obscal/report/report_data.h"

namespace obscal::tools {

// `consistency` is null when the check was not run (--no-consistency-check): `consistency_note` says so.
report::ReportData calibrationReport(const LoadedInput& input, const CalibratorOptions& options,
                                     const CalibrationEstimate& estimate, const ConsistencyResult* consistency,
                                     const std::string& consistency_note);

}  // namespace obscal::tools
