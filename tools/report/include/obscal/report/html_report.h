// The calibration report: one self-contained HTML page (inline CSS, inline SVG plots, no script,
// nothing loaded from elsewhere) that shows why each parameter is, or is not, trusted.
//
// Contract
//   renderHtmlReport(data) returns a complete UTF-8 HTML5 document. Its Content-Security-Policy
//   forbids every script and every external load, so a browser opening it from a file or a ticket
//   attachment runs nothing and fetches nothing. Structure (stable ids, tests and users rely on them):
//     #verdict        first on the page: trusted or not, and for every untrusted block its verdict,
//                     reason and advice (what a user sees on the first screen);
//     #parameters     the parameter table (value, standard deviation, tolerance, verdict, trusted,
//                     unobservable directions, reason, advice), as in the result file;
//     #trajectories   top view and height over time of the tracks (svg #plot-top-view, #plot-height);
//     #residuals      one plot per residual series (#plot-residual-<k>), outliers marked;
//     #time-offset    correlation against shift with the chosen peak and runner-up (#plot-time-offset);
//     #observability  per block, the windows' standard deviation against the tolerance, on a log
//                     axis, with the windows' motion classes as coloured bands (#plot-observability-<k>);
//     #consistency    per block the two halves and the whole with covariance ellipses (3-axis
//                     blocks: #plot-consistency-<k>-xy, -xz, -yz; 1-axis: #plot-consistency-<k>);
//     #input          per stream what was read, used and rejected, and the counts.
//   Every section is present; one without data has class "unavailable" and says
//   "Not available: <reason>". Every string from `data` is escaped (html_escape.h).
// writeHtmlReport writes the page atomically (obscal::io::writeTextFileAtomically): the file is
// complete or absent; throws obscal::Error naming the path when it cannot be written.
#pragma once

#include <string>

#include "obscal/report/report_data.h"

namespace obscal::report {

std::string renderHtmlReport(const ReportData& data);

// The obscal version the report names (the CMake project version).
std::string obscalVersion();

void writeHtmlReport(const std::string& path, const ReportData& data);

}  // namespace obscal::report
