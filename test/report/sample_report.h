// A complete ReportData with every section filled (deterministic, fixed seed), and strings that a
// hostile input could carry, for the report tests.
#pragma once

#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "obscal/report/report_data.h"

namespace obscal::test {

inline const std::string& hostileText() {
  static const std::string text = std::string("<script>alert(\"pwned\")</script>' onmouseover='x' &amp; \x7F ") +
                                  "\xC0\xAF \xFF tail";
  return text;
}

inline report::ReportData sampleReport(const std::string& injected = hostileText()) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 1.0);
  report::ReportData d;
  d.title = "obscal_calibrate: " + injected;
  d.tool = "obscal_calibrate";
  d.version = "0.1.0";
  d.status = "initialised " + injected;
  d.valid = true;
  d.all_trusted = false;
  d.parameters = {
      {"extrinsic_rotation", "observable", true, "deg", {0.1, -0.2, 45.0}, {0.02, 0.02, 0.02}, 0.5, {}, "", ""},
      {"extrinsic_translation", "unobservable", false, "cm", {25.0, -10.0, 0.0}, {0.08, 0.08, kInf}, 2.0,
       {Eigen::Vector3d(0.0, 0.0, 1.0)}, "planar motion " + injected, "rotate about a second axis " + injected},
      {"time_offset", "observable", true, "ms", {35.0}, {0.2}, 2.0, {}, "", ""}};

  report::TrajectorySection trajectories;
  trajectories.note = "aligned " + injected;
  for (int track = 0; track < 2; ++track) {
    report::Track t;
    t.label = track == 0 ? "measured " + injected : "predicted";
    for (int k = 0; k < 600; ++k) {
      const double s = 0.1 * k;
      t.t_s.push_back(s);
      t.position_m.emplace_back(std::cos(0.3 * s) + 0.01 * track, std::sin(0.5 * s), 0.4 + 0.001 * noise(rng));
    }
    trajectories.tracks.push_back(t);
  }
  d.trajectories = trajectories;

  report::ResidualSection residuals;
  residuals.note = "model residuals " + injected;
  residuals.outlier_rule = "chi-square " + injected;
  for (const char* label : {"rotation", "position"}) {
    report::ResidualSeries s;
    s.label = label;
    s.unit = label[0] == 'r' ? "deg" : "cm";
    for (int k = 0; k < 1200; ++k) {
      s.t_s.push_back(0.05 * k);
      s.value.push_back(std::abs(noise(rng)) * 0.1);
      s.outlier.push_back(k % 300 == 150);
      if (s.outlier.back()) s.value.back() = 2.0;
    }
    residuals.series.push_back(s);
  }
  d.residuals = residuals;

  report::CorrelationCurve curve;
  for (int k = -100; k <= 100; ++k) {
    const double tau = 0.01 * k;
    curve.tau_s.push_back(tau);
    curve.ncc.push_back(0.9 * std::exp(-std::pow((tau - 0.035) / 0.05, 2)) +
                        0.5 * std::exp(-std::pow((tau + 0.6) / 0.05, 2)));
  }
  curve.chosen_tau_s = 0.035, curve.chosen_ncc = 0.9;
  curve.runner_up_tau_s = -0.6, curve.runner_up_ncc = 0.5;
  curve.note = "rotation rates " + injected;
  d.time_offset = curve;

  report::ObservabilitySection observability;
  observability.note = "windows " + injected;
  observability.block_names = {"extrinsic_rotation", "extrinsic_translation", "time_offset"};
  observability.block_units = {"deg", "cm", "ms"};
  observability.tolerances = {0.5, 2.0, 2.0};
  for (int w = 0; w < 6; ++w) {
    report::ObservabilityWindow window;
    window.start_s = 10.0 * w, window.end_s = 10.0 * w + 9.9;
    window.motion_classes = {w < 3 ? "one_axis_rotation" : "general", injected};
    window.stddev = {0.02, w < 3 ? kInf : 1.5, 0.3};
    observability.windows.push_back(window);
  }
  d.observability = observability;

  report::ConsistencySection consistency;
  consistency.note = "split-half distances " + injected;
  consistency.first_half_start_s = 0, consistency.first_half_end_s = 30, consistency.second_half_end_s = 60;
  for (const char* name : {"extrinsic_rotation", "time_offset"}) {
    report::ConsistencyBlock block;
    block.name = name;
    const int n = name[0] == 'e' ? 3 : 1;
    block.unit = n == 3 ? "deg" : "ms";
    block.axes = n == 3 ? std::vector<std::string>{"x", "y", "z"} : std::vector<std::string>{"tau"};
    for (int e = 0; e < 3; ++e) {
      report::BlockEstimate estimate;
      estimate.label = e == 0 ? "first half" : e == 1 ? "second half" : "whole";
      estimate.value = Eigen::VectorXd::Constant(n, 0.01 * e);
      estimate.covariance = Eigen::MatrixXd::Identity(n, n) * 4e-4;
      block.estimates.push_back(estimate);
    }
    block.distance_sigma = 0.5;
    block.verdict = "consistent " + injected;
    consistency.blocks.push_back(block);
  }
  d.consistency = consistency;

  report::InputSummary input;
  input.streams.push_back({"local", "bag [" + injected + "]", {{"messages", "6001"}, {injected, injected}}});
  input.streams.push_back({"global", "bag [/global/pose]", {{"messages", "1200"}}});
  input.counts = {{"keyframes", "1200"}};
  d.input = input;
  return d;
}

}  // namespace obscal::test
