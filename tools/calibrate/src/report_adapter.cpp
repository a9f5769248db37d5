#include "report_adapter.h"

#include <algorithm>
#include <cstdio>

#include "obscal/calib/consistency_check.h"
#include "obscal/report/html_report.h"
#include "obscal/report/estimate_report.h"
#include "report_alignment.h"
#include "report_observability.h"
#include "report_time_offset.h"

namespace obscal::tools {
namespace {

constexpr double kGapS = 0.5;  // the calibrator's default max_local_gap_s

std::string seconds(double v) {
  char buffer[40];
  std::snprintf(buffer, sizeof(buffer), "%.6g", v);
  return buffer;
}

// A stamp in seconds with millisecond digits (epoch stamps need more than 6 significant digits).
std::string stamp(Timestamp t_ns) {
  char buffer[40];
  std::snprintf(buffer, sizeof(buffer), "%.3f", toSeconds(t_ns));
  return buffer;
}

// Median rate, gaps longer than kGapS (count and longest) of a stamp sequence.
void addTiming(std::vector<Timestamp> stamps, report::InputStreamSummary& out) {
  if (stamps.size() < 2) return;
  std::vector<double> dt;
  for (std::size_t k = 1; k < stamps.size(); ++k) dt.push_back(toSeconds(stamps[k] - stamps[k - 1]));
  double longest = *std::max_element(dt.begin(), dt.end());
  const std::size_t gaps = static_cast<std::size_t>(std::count_if(dt.begin(), dt.end(), [](double d) { return d > kGapS; }));
  std::nth_element(dt.begin(), dt.begin() + static_cast<long>(dt.size() / 2), dt.end());
  const double median = dt[dt.size() / 2];
  out.facts.emplace_back("median rate [Hz]", median > 0 ? seconds(1.0 / median) : "inf");
  out.facts.emplace_back("gaps > 0.5 s", std::to_string(gaps));
  out.facts.emplace_back("longest gap [s]", seconds(longest));
}

report::InputStreamSummary streamSummary(const io::StreamSummary& s, const std::vector<Timestamp>& stamps) {
  report::InputStreamSummary out;
  out.role = s.role;
  out.source = s.source;
  out.facts = {{"format", s.report.format},
               {"messages", std::to_string(s.report.data_lines)},
               {"used", std::to_string(s.report.accepted)},
               {"rejected: invalid", std::to_string(s.report.invalid_lines)},
               {"rejected: duplicate stamps", std::to_string(s.report.duplicate_stamps)},
               {"reordered", std::to_string(s.report.out_of_order)},
               {"span [s]", stamp(s.first_ns) + " .. " + stamp(s.last_ns)},
               {"duration [s]", seconds(toSeconds(s.last_ns - s.first_ns))}};
  if (s.skipped_no_fix > 0) out.facts.emplace_back("rejected: no fix", std::to_string(s.skipped_no_fix));
  addTiming(stamps, out);
  for (const io::ReadIssue& issue : s.report.issues) {
    out.facts.emplace_back("issue (line " + std::to_string(issue.line) + ")", issue.message);
  }
  return out;
}

report::InputSummary inputSummary(const LoadedInput& input, const CalibrationEstimate& estimate) {
  std::vector<Timestamp> local, global;
  for (const StampedPose& p : input.local.poses) local.push_back(p.t_ns);
  for (const StampedPose& p : input.global.poses) global.push_back(p.t_ns);
  for (const StampedPosition& p : input.global.positions) global.push_back(p.t_ns);
  report::InputSummary out;
  out.streams.push_back(streamSummary(input.local.summary, local));
  out.streams.push_back(streamSummary(input.global.summary, global));
  if (!input.global.enu_origin.empty()) out.streams.back().facts.emplace_back("ENU origin lat lon alt", input.global.enu_origin);
  out.counts = report::countRows(estimate.counts);
  return out;
}

report::ConsistencySection consistencySection(const CalibrationEstimate& estimate, const ConsistencyResult& check,
                                              Timestamp t0_ns) {
  report::ConsistencySection out;
  out.note = check.note;
  out.first_half_start_s = toSeconds(check.begin_ns - t0_ns);
  out.first_half_end_s = toSeconds(check.middle_ns - t0_ns);
  out.second_half_end_s = toSeconds(check.end_ns - t0_ns);
  for (const ParameterReport& p : estimate.parameters) {
    report::ConsistencyBlock block;
    block.name = calibrationBlockName(p.block);
    block.unit = report::displayUnit(p.block);
    block.axes = p.block == CalibrationBlock::kTimeOffset ? std::vector<std::string>{"tau"}
                                                          : std::vector<std::string>{"x", "y", "z"};
    block.estimates = {report::blockEstimate("first half", check.halves[0], p.block),
                       report::blockEstimate("second half", check.halves[1], p.block),
                       report::blockEstimate("whole", estimate, p.block)};
    const auto judged = std::find_if(check.distances_sigma.begin(), check.distances_sigma.end(),
                                     [&](const auto& d) { return d.first == p.block; });
    if (judged != check.distances_sigma.end()) {
      block.distance_sigma = judged->second;
      const double quantile = splitHalfQuantile(static_cast<int>(p.stddev.size()));
      const bool consistent = judged->second * judged->second <= quantile;
      block.verdict = std::string(consistent ? "consistent" : "inconsistent") + ": the halves differ by " +
                      seconds(judged->second) + " standard deviations of their difference" +
                      (consistent ? "" : " (beyond the 99.9 % chi-square quantile): not trusted");
    } else {
      block.verdict = "not judged: the block is not trusted in the whole estimate or not determined by both halves";
    }
    out.blocks.push_back(std::move(block));
  }
  return out;
}

std::string title(const LoadedInput& input) {
  return "obscal_calibrate: " + input.local.summary.source + " vs " + input.global.summary.source;
}

}  // namespace

report::ReportData calibrationReport(const LoadedInput& input, const CalibratorOptions& options,
                                     const CalibrationEstimate& estimate, const ConsistencyResult* consistency,
                                     const std::string& consistency_note) {
  report::ReportData data;
  data.title = title(input);
  data.tool = "obscal_calibrate";
  data.version = report::obscalVersion();
  report::setEstimate(data, estimate);
  const Timestamp t0 = input.global.summary.first_ns;

  std::string why_not;
  const std::optional<AlignedView> view = alignedView(input, options, estimate, t0, why_not);
  if (view) {
    data.trajectories = view->trajectories;
    data.residuals = view->residuals;
    data.observability = observabilityOverTime(input, options, estimate, view->T_ao, t0, data.observability_unavailable);
  } else {
    data.trajectories_unavailable = data.residuals_unavailable = data.observability_unavailable = why_not;
  }
  data.time_offset = timeOffsetCurve(estimate, data.time_offset_unavailable);
  if (consistency && consistency->checked && consistency->halves.size() == 2) {
    data.consistency = consistencySection(estimate, *consistency, t0);
  } else {
    data.consistency_unavailable = consistency_note;
  }
  data.input = inputSummary(input, estimate);
  return data;
}

}  // namespace obscal::tools
