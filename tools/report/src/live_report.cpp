#include "obscal/report/live_report.h"

#include "obscal/report/estimate_report.h"
#include "obscal/report/html_report.h"

namespace obscal::report {
namespace {

std::string leafText(const output::Document& v) {
  if (v.is_string()) return v.get<std::string>();
  return v.dump();
}

void flatten(const output::Document& v, const std::string& prefix, std::vector<std::pair<std::string, std::string>>& out) {
  if (v.is_object()) {
    for (auto it = v.begin(); it != v.end(); ++it) flatten(it.value(), prefix.empty() ? it.key() : prefix + "." + it.key(), out);
  } else {
    out.emplace_back(prefix, leafText(v));
  }
}

}  // namespace

ReportData liveReport(const std::string& tool, const std::string& title, const CalibrationEstimate& estimate,
                      const output::Document& input) {
  ReportData data;
  data.title = title;
  data.tool = tool;
  data.version = report::obscalVersion();
  setEstimate(data, estimate);
  const std::string no_history = tool + " streams the measurements into the calibrator and keeps no history of them";
  data.trajectories_unavailable = no_history + " (run obscal_calibrate on a recording for the aligned trajectories)";
  data.residuals_unavailable = no_history + " (no residuals)";
  data.time_offset_unavailable =
      tool + " does not keep the time-offset initialisation's correlation (the calibrator runs it internally)";
  data.observability_unavailable = no_history + " (the per-window analysis needs the whole recording)";
  data.consistency_unavailable = "the live tools do not run the split-half check (obscal_calibrate does)";

  InputSummary summary;
  for (auto it = input.begin(); it != input.end(); ++it) {
    if (it.value().is_object()) {
      InputStreamSummary stream;
      stream.role = it.key();
      const output::Document& s = it.value();
      for (const char* key : {"source", "channel", "topic"}) {
        if (stream.source.empty() && s.contains(key)) stream.source = leafText(s[key]);
      }
      flatten(s, "", stream.facts);
      summary.streams.push_back(std::move(stream));
    } else {
      summary.counts.emplace_back(it.key(), leafText(it.value()));
    }
  }
  for (const auto& row : countRows(estimate.counts)) summary.counts.push_back(row);
  data.input = std::move(summary);
  return data;
}

}  // namespace obscal::report
