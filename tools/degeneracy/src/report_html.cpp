#include "report_html.h"

#include <cmath>

#include "obscal/output/null_direction_text.h"
#include "obscal/report/html_report.h"
#include "obscal/report/display_units.h"

namespace obscal::degeneracy {
namespace {

double largest(const Eigen::VectorXd& v) { return v.size() ? v.maxCoeff() : NAN; }

report::ParameterRow parameterRow(CalibrationBlock block, const WindowReport& overall) {
  const std::string name = calibrationBlockName(block);
  const double scale = report::displayScale(block);
  report::ParameterRow row;
  row.name = name;
  row.unit = report::displayUnit(block);
  const CalibrationBlockReport* b = overall.analysis.findBlock(block);
  if (b == nullptr) {
    row.verdict = "not_applicable";
    row.reason = "the global position sensor has no orientation";
    return row;
  }
  row.verdict = verdictName(b->verdict);
  row.trusted = b->verdict == Verdict::kObservable;
  for (Eigen::Index k = 0; k < b->standard_deviation.size(); ++k) row.stddev.push_back(b->standard_deviation[k] * scale);
  row.tolerance = b->tolerance * scale;
  for (const Eigen::VectorXd& d : b->unobservable_directions) {
    if (d.size() == 3) row.unobservable_directions.push_back(d);
  }
  if (b->verdict != Verdict::kObservable) {
    for (const NullDirection* d : overall.causesOf(block)) {
      const std::string advice = output::nullDirectionAdvice(*d);
      row.reason += (row.reason.empty() ? "" : "; ") + output::nullDirectionMeaning(*d) + " (" +
                    motionClassDescription(d->cause) + ")";
      if (row.advice.find(advice) == std::string::npos) row.advice += (row.advice.empty() ? "" : "; ") + advice;
    }
    if (row.reason.empty()) {
      row.reason = b->verdict == Verdict::kWeaklyObservable
                       ? "the standard deviation exceeds the tolerance: the motion excites this block too little"
                       : "undetermined by this motion";
    }
  }
  return row;
}

report::ObservabilityWindow windowRow(const WindowReport& w, Timestamp t0) {
  report::ObservabilityWindow out;
  out.start_s = toSeconds(w.start_ns - t0);
  out.end_s = toSeconds(w.end_ns - t0);
  for (MotionClass c : w.motion.classes) out.motion_classes.push_back(motionClassName(c));
  for (CalibrationBlock block : allCalibrationBlocks()) {
    const CalibrationBlockReport* b = w.analysis.findBlock(block);
    if (b) out.stddev.push_back(largest(b->standard_deviation) * report::displayScale(block));
  }
  return out;
}

}  // namespace

report::ReportData degeneracyReport(const RunDescription& run, const DegeneracyOptions& options,
                                    const std::vector<MotionSample>& samples, const WindowReport& overall,
                                    const std::vector<WindowReport>& windows) {
  report::ReportData data;
  data.title = "obscal_degeneracy: " + run.source;
  data.tool = "obscal_degeneracy";
  data.version = report::obscalVersion();
  data.status = "configuration " + sensorConfigurationName(options.configuration) + ": " +
                sensorConfigurationDescription(options.configuration) + "; " + std::to_string(run.poses) + " poses";
  data.valid = true;
  data.all_trusted = overall.analysis.allObservable();
  for (CalibrationBlock block : allCalibrationBlocks()) data.parameters.push_back(parameterRow(block, overall));
  const Timestamp t0 = samples.empty() ? 0 : samples.front().t_ns;

  report::TrajectorySection trajectory;
  trajectory.note = "The analysed poses (body positions in their own frame); the degeneracy checker has no second "
                    "stream to align.";
  report::Track track;
  track.label = "analysed trajectory";
  const std::size_t stride = std::max<std::size_t>(1, (samples.size() + 1999) / 2000);
  for (std::size_t k = 0; k < samples.size(); k += stride) {
    track.t_s.push_back(toSeconds(samples[k].t_ns - t0));
    track.position_m.push_back(samples[k].T_ab.translation());
  }
  trajectory.tracks.push_back(std::move(track));
  data.trajectories = std::move(trajectory);

  const std::string no_second = "the degeneracy checker analyses a trajectory alone, without measurements of the "
                                "second sensor";
  data.residuals_unavailable = no_second + " (no residuals)";
  data.time_offset_unavailable = no_second + " (no time-offset search)";
  data.consistency_unavailable = no_second + " (the split-half check is part of obscal_calibrate)";

  report::ObservabilitySection observability;
  observability.note = "Per window, the posterior standard deviation (largest axis) of each calibration block against "
                       "its tolerance; infinite: structurally unobservable. Bands: the window's motion class. "
                       "Assumed: " ;
  for (std::size_t k = 0; k < run.assumptions.size(); ++k) {
    observability.note += (k ? "; " : "") + run.assumptions[k];
  }
  if (windows.empty()) observability.note += ". --window 0: the whole input is the only window.";
  for (CalibrationBlock block : allCalibrationBlocks()) {
    const CalibrationBlockReport* b = overall.analysis.findBlock(block);
    if (!b) continue;
    const std::string name = calibrationBlockName(block);
    observability.block_names.push_back(name);
    observability.block_units.push_back(report::displayUnit(block));
    observability.tolerances.push_back(b->tolerance * report::displayScale(block));
  }
  for (const WindowReport& w : windows.empty() ? std::vector<WindowReport>{overall} : windows) {
    observability.windows.push_back(windowRow(w, t0));
  }
  data.observability = std::move(observability);

  report::InputSummary input;
  report::InputStreamSummary stream;
  stream.role = "trajectory";
  stream.source = run.source;
  stream.facts = {{"format", run.format}, {"poses used", std::to_string(run.poses)}};
  if (samples.size() >= 2) {
    const double duration = toSeconds(samples.back().t_ns - samples.front().t_ns);
    stream.facts.emplace_back("duration [s]", std::to_string(duration));
    stream.facts.emplace_back("mean rate [Hz]", std::to_string(static_cast<double>(samples.size() - 1) / duration));
  }
  input.streams.push_back(std::move(stream));
  data.input = std::move(input);
  return data;
}

}  // namespace obscal::degeneracy
