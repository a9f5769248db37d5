// The plotted sections of the HTML report (html_report.h states their ids): each function returns
// the inner HTML of its <section> for data that are present.
#pragma once

#include <string>

#include "obscal/report/report_data.h"

namespace obscal::report::detail {

std::string trajectoriesSection(const TrajectorySection& section);
std::string residualsSection(const ResidualSection& section);
std::string timeOffsetSection(const CorrelationCurve& curve);
std::string observabilitySection(const ObservabilitySection& section);
std::string consistencySection(const ConsistencySection& section);

}  // namespace obscal::report::detail
