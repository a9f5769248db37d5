#include "report_json.h"

#include <cmath>

#include "obscal/output/null_direction_text.h"

namespace obscal::degeneracy {
namespace {

nlohmann::json vectorJson(const Eigen::VectorXd& v) {
  nlohmann::json out = nlohmann::json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (std::isfinite(v(i))) {
      out.push_back(v(i));
    } else {
      out.push_back(nullptr);
    }
  }
  return out;
}

nlohmann::json directionJson(const NullDirection& d) {
  return {{"motion_class", motionClassName(d.cause)},
          {"meaning", output::nullDirectionMeaning(d)},
          {"advice", output::nullDirectionAdvice(d)},
          {"structural", d.in_nullspace}};
}

const char* unitOf(CalibrationBlock block) {
  switch (block) {
    case CalibrationBlock::kExtrinsicRotation: return "rad";
    case CalibrationBlock::kExtrinsicTranslation: return "m";
    case CalibrationBlock::kTimeOffset: return "s";
  }
  return "";
}

}  // namespace

nlohmann::json windowJson(const WindowReport& report, const DegeneracyOptions& options) {
  nlohmann::json w;
  w["start_s"] = toSeconds(report.start_ns);
  w["end_s"] = toSeconds(report.end_ns);
  w["samples"] = report.samples;
  w["rank"] = report.analysis.rank;
  w["nullity"] = report.analysis.nullity;
  w["structural_level"] = report.analysis.structural_level;
  w["normalized_singular_values"] = vectorJson(report.analysis.normalized_singular_values);
  nlohmann::json classes = nlohmann::json::array();
  for (MotionClass c : report.motion.classes) classes.push_back(motionClassName(c));
  w["motion_classes"] = classes;
  if (options.configuration == SensorConfiguration::kImuCamera) w["vins_cases"] = vinsCases(report.motion);
  nlohmann::json directions = nlohmann::json::array();
  for (const NullDirection& d : report.directions) directions.push_back(directionJson(d));
  w["null_directions"] = directions;
  w["unexplained_nullity"] = report.unexplained_nullity;

  nlohmann::json calibration;
  for (CalibrationBlock block : allCalibrationBlocks()) {
    const CalibrationBlockReport* b = report.analysis.findBlock(block);
    nlohmann::json entry;
    entry["unit"] = unitOf(block);
    if (b == nullptr) {
      entry["verdict"] = "not_applicable";
      calibration[calibrationBlockName(block)] = entry;
      continue;
    }
    entry["verdict"] = verdictName(b->verdict);
    entry["tolerance"] = b->tolerance;
    entry["standard_deviation"] = vectorJson(b->standard_deviation);
    nlohmann::json unobservable = nlohmann::json::array();
    for (const Eigen::VectorXd& d : b->unobservable_directions) unobservable.push_back(vectorJson(d));
    entry["unobservable_directions"] = unobservable;
    nlohmann::json weak = nlohmann::json::array();
    for (const WeakDirection& d : b->weak_directions) {
      weak.push_back({{"direction", vectorJson(d.direction)}, {"standard_deviation", d.standard_deviation}});
    }
    entry["weak_directions"] = weak;
    nlohmann::json causes = nlohmann::json::array();
    if (b->verdict != Verdict::kObservable) {
      for (const NullDirection* d : report.causesOf(block)) causes.push_back(directionJson(*d));
    }
    entry["causes"] = causes;
    calibration[calibrationBlockName(block)] = entry;
  }
  w["calibration"] = calibration;
  w["all_observable"] = report.analysis.allObservable();
  return w;
}

nlohmann::json runJson(const RunDescription& run, const DegeneracyOptions& options, const WindowReport& overall,
                       const std::vector<WindowReport>& windows) {
  nlohmann::json out;
  out["schema"] = "obscal_degeneracy/1";
  out["configuration"] = sensorConfigurationName(options.configuration);
  out["configuration_description"] = sensorConfigurationDescription(options.configuration);
  out["input"] = {{"source", run.source}, {"format", run.format}, {"poses", run.poses}};
  out["window_s"] = run.window_s;
  out["assumptions"] = run.assumptions;
  if (odometryIsProcessModel(options.configuration)) {
    // Zero: the odometry was taken as exact (--exact-odometry). scale_estimated: its scale and scale
    // drift taken as unknown (false with --metric-odometry or exact odometry).
    out["odometry_noise"] = {{"rotation_rad_per_sqrt_s", options.odometry_noise.rotation_rad_per_sqrt_s},
                             {"translation_m_per_sqrt_s", options.odometry_noise.translation_m_per_sqrt_s},
                             {"scale_estimated", options.odometry_noise.scale_estimated}};
  }
  out["tolerances"] = {{"rotation_rad", options.tolerances.rotation_rad},
                       {"translation_m", options.tolerances.translation_m},
                       {"time_s", options.tolerances.time_s}};
  out["overall"] = windowJson(overall, options);
  nlohmann::json list = nlohmann::json::array();
  for (const WindowReport& w : windows) list.push_back(windowJson(w, options));
  out["windows"] = list;
  out["all_observable"] = overall.analysis.allObservable();
  return out;
}

}  // namespace obscal::degeneracy
