// obscal_degeneracy's HTML report (--report FILE.html; docs/report.md): fills report::ReportData
// from the analysis of the whole input and of each window.
//
// Parameters: the whole input's verdict per calibration block (trusted = observable), standard
// deviations, unobservable directions, and as reason and advice the meanings and advice of the
// motion classes that cause the block's verdict. Trajectory: the analysed poses (there is no second
// stream). Observability: the windows (or the whole input as one window when --window is 0).
// Residuals, time-offset search and consistency check say "not available": the checker has only
// a trajectory, no measurements of a second sensor. Times are seconds from the first pose.
#pragma once

#include <vector>

#include "obscal/observability/degeneracy_check.h"
#include "obscal/report/report_data.h"
#include "report_json.h"

namespace obscal::degeneracy {

report::ReportData degeneracyReport(const RunDescription& run, const DegeneracyOptions& options,
                                    const std::vector<MotionSample>& samples, const WindowReport& overall,
                                    const std::vector<WindowReport>& windows);

}  // namespace obscal::degeneracy
