#include "plot_sections.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "format.h"
#include "obscal/report/html_escape.h"
#include "obscal/report/svg_plot.h"

namespace obscal::report::detail {
namespace {

const char* const kPalette[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#17becf"};
constexpr const char* kOutlierColor = "#d62728";

std::string color(std::size_t k) { return kPalette[k % (sizeof(kPalette) / sizeof(kPalette[0]))]; }

std::string paragraph(const std::string& text, const std::string& css = "note") {
  return text.empty() ? "" : "<p class=\"" + css + "\">" + escapeHtml(text) + "</p>\n";
}

// Human wording and band colour of a motion class (calib/observability motion_classes.h names).
struct ClassStyle {
  std::string label;
  std::string color;
};
ClassStyle motionClassStyle(const std::string& name) {
  static const std::map<std::string, ClassStyle> styles = {
      {"one_axis_rotation", {"planar (one rotation axis)", "#ffd27f"}},
      {"constant_angular_and_linear_velocity", {"constant velocity and rotation rate", "#9fd3ff"}},
      {"constant_rotation", {"no rotation", "#c7b3e6"}},
      {"one_axis_translation_without_rotation", {"straight line, no rotation", "#f4a6a6"}},
      {"constant_velocity_without_rotation", {"constant velocity, no rotation", "#f7b6d2"}},
      {"one_axis_rotation_without_translation", {"rotation about one axis in place", "#b5e3a8"}},
      {"constant_angular_velocity_without_translation", {"constant rotation rate in place", "#a8e3d8"}},
      {"no_motion", {"standing still", "#c8c8c8"}},
      {"constant_body_acceleration", {"constant acceleration", "#e6d3a3"}},
  };
  const auto it = styles.find(name);
  if (it != styles.end()) return it->second;
  return {name, "#dddddd"};
}

std::vector<double> component(const std::vector<Eigen::Vector3d>& v, int axis) {
  std::vector<double> out;
  out.reserve(v.size());
  for (const Eigen::Vector3d& p : v) out.push_back(p[axis]);
  return out;
}

}  // namespace

std::string trajectoriesSection(const TrajectorySection& section) {
  std::vector<double> xs, ys, zs, ts;
  for (const Track& track : section.tracks) {
    const auto x = component(track.position_m, 0), y = component(track.position_m, 1),
               z = component(track.position_m, 2);
    xs.insert(xs.end(), x.begin(), x.end());
    ys.insert(ys.end(), y.begin(), y.end());
    zs.insert(zs.end(), z.begin(), z.end());
    ts.insert(ts.end(), track.t_s.begin(), track.t_s.end());
  }
  SvgPlot top("plot-top-view", "Top view", fitAxis(xs, "x [m]"), fitAxis(ys, "y [m]"), 600, 420);
  top.equalAspect();
  SvgPlot height("plot-height", "Height over time", fitAxis(ts, "time [s]"), fitAxis(zs, "z [m]"));
  for (std::size_t k = 0; k < section.tracks.size(); ++k) {
    const Track& track = section.tracks[k];
    const bool dashed = k > 0;
    top.line(component(track.position_m, 0), component(track.position_m, 1), color(k), track.label, dashed);
    height.line(track.t_s, component(track.position_m, 2), color(k), track.label, dashed);
  }
  return paragraph(section.note) + "<div class=\"plots\">" + top.render() + height.render() + "</div>\n";
}

std::string residualsSection(const ResidualSection& section) {
  std::string out = paragraph(section.note) + paragraph(section.outlier_rule);
  out += "<div class=\"plots\">";
  for (std::size_t k = 0; k < section.series.size(); ++k) {
    const ResidualSeries& s = section.series[k];
    std::vector<double> ox, oy;
    for (std::size_t i = 0; i < s.value.size() && i < s.t_s.size(); ++i) {
      if (i < s.outlier.size() && s.outlier[i]) ox.push_back(s.t_s[i]), oy.push_back(s.value[i]);
    }
    SvgPlot plot("plot-residual-" + std::to_string(k), "Residual: " + s.label, fitAxis(s.t_s, "time [s]"),
                 fitAxis(s.value, s.label + " [" + s.unit + "]", true));
    plot.line(s.t_s, s.value, color(0), s.label + " residual");
    plot.markers(ox, oy, kOutlierColor, "outlier");
    out += plot.render();
  }
  return out + "</div>\n";
}

std::string timeOffsetSection(const CorrelationCurve& curve) {
  std::vector<double> tau_ms;
  for (double t : curve.tau_s) tau_ms.push_back(1e3 * t);
  std::vector<double> ys = curve.ncc;
  ys.push_back(curve.chosen_ncc);
  SvgPlot plot("plot-time-offset", "Correlation against time shift", fitAxis(tau_ms, "tau_bc [ms]"),
               fitAxis(ys, "normalised cross-correlation"));
  plot.line(tau_ms, curve.ncc, color(0), "NCC");
  plot.verticalLine(1e3 * curve.chosen_tau_s, color(2), "chosen peak " + number(1e3 * curve.chosen_tau_s) + " ms");
  plot.markers({1e3 * curve.chosen_tau_s}, {curve.chosen_ncc}, color(2), "");
  std::string runner_up = "no separate runner-up peak";
  if (curve.runner_up_tau_s && curve.runner_up_ncc) {
    plot.verticalLine(1e3 * *curve.runner_up_tau_s, color(4), "runner-up " + number(1e3 * *curve.runner_up_tau_s) + " ms");
    plot.markers({1e3 * *curve.runner_up_tau_s}, {*curve.runner_up_ncc}, color(4), "");
    runner_up = "runner-up at " + number(1e3 * *curve.runner_up_tau_s) + " ms (NCC " + number(*curve.runner_up_ncc, 3) +
                ", margin " + number(curve.chosen_ncc - *curve.runner_up_ncc, 3) + ")";
  }
  return paragraph(curve.note) +
         paragraph("chosen peak at " + number(1e3 * curve.chosen_tau_s) + " ms (NCC " + number(curve.chosen_ncc, 3) +
                   "); " + runner_up) +
         "<div class=\"plots\">" + plot.render() + "</div>\n";
}

std::string observabilitySection(const ObservabilitySection& section) {
  std::string out = paragraph(section.note);
  std::vector<double> ts;
  for (const ObservabilityWindow& w : section.windows) ts.push_back(w.start_s), ts.push_back(w.end_s);
  out += "<div class=\"plots\">";
  for (std::size_t b = 0; b < section.block_names.size(); ++b) {
    const std::string unit = b < section.block_units.size() ? section.block_units[b] : "";
    const double tolerance = b < section.tolerances.size() ? section.tolerances[b] : NAN;
    std::vector<double> values{tolerance}, x, y, inf_x, inf_y;
    for (const ObservabilityWindow& w : section.windows) {
      const double s = b < w.stddev.size() ? w.stddev[b] : NAN;
      values.push_back(s);
      x.push_back(w.start_s), x.push_back(w.end_s);
      y.push_back(s), y.push_back(s);
      if (std::isinf(s)) inf_x.push_back(0.5 * (w.start_s + w.end_s)), inf_y.push_back(s);
      x.push_back(NAN), y.push_back(NAN);  // each window is its own segment
    }
    Axis y_axis = fitLogAxis(values, "std [" + unit + "]");
    SvgPlot plot("plot-observability-" + std::to_string(b), section.block_names[b] + ": posterior std per window",
                 fitAxis(ts, "time [s]"), y_axis);
    for (const ObservabilityWindow& w : section.windows) {
      for (const std::string& c : w.motion_classes) {
        if (c == "general") continue;
        const ClassStyle style = motionClassStyle(c);
        plot.band(w.start_s, w.end_s, style.color, style.label);
      }
    }
    plot.line(x, y, color(0), "std (largest axis)");
    plot.markers(inf_x, inf_y, kOutlierColor, "unobservable (infinite std)", 4.0);
    plot.horizontalLine(tolerance, color(2), "tolerance " + number(tolerance) + " " + unit);
    out += plot.render();
  }
  out += "</div>\n<table class=\"windows\"><tr><th>window [s]</th><th>motion</th>";
  for (std::size_t b = 0; b < section.block_names.size(); ++b) {
    out += "<th>" + escapeHtml(section.block_names[b]) + " std [" +
           escapeHtml(b < section.block_units.size() ? section.block_units[b] : "") + "]</th>";
  }
  out += "</tr>\n";
  for (const ObservabilityWindow& w : section.windows) {
    std::string classes;
    for (const std::string& c : w.motion_classes) classes += (classes.empty() ? "" : ", ") + motionClassStyle(c).label;
    out += "<tr><td>" + number(w.start_s) + " - " + number(w.end_s) + "</td><td>" + escapeHtml(classes) + "</td>";
    for (std::size_t b = 0; b < section.block_names.size(); ++b) {
      const double s = b < w.stddev.size() ? w.stddev[b] : NAN;
      const bool within = b < section.tolerances.size() && s <= section.tolerances[b];
      out += std::string("<td class=\"") + (within ? "good" : "bad") + "\">" + number(s, 3) + "</td>";
    }
    out += "</tr>\n";
  }
  return out + "</table>\n";
}

std::string consistencySection(const ConsistencySection& section) {
  std::string out = paragraph(section.note);
  out += paragraph("first half " + number(section.first_half_start_s) + " - " + number(section.first_half_end_s) +
                   " s, second half " + number(section.first_half_end_s) + " - " + number(section.second_half_end_s) +
                   " s; ellipses and bars at 2 standard deviations of each estimate.");
  for (std::size_t b = 0; b < section.blocks.size(); ++b) {
    const ConsistencyBlock& block = section.blocks[b];
    out += "<h3>" + escapeHtml(block.name) + "</h3>\n" + paragraph(block.verdict, "verdict-line");
    out += "<div class=\"plots\">";
    const std::string id = "plot-consistency-" + std::to_string(b);
    if (block.axes.size() >= 3) {
      const int pairs[3][2] = {{0, 1}, {0, 2}, {1, 2}};
      const char* names[3] = {"xy", "xz", "yz"};
      for (int p = 0; p < 3; ++p) {
        const int i = pairs[p][0], j = pairs[p][1];
        std::vector<double> xs, ys;
        for (const BlockEstimate& e : block.estimates) {
          if (e.value.size() <= std::max(i, j)) continue;
          const double si = std::sqrt(e.covariance(i, i)), sj = std::sqrt(e.covariance(j, j));
          for (double k : {-2.0, 0.0, 2.0}) {
            xs.push_back(e.value[i] + (std::isfinite(si) ? k * si : 0.0));
            ys.push_back(e.value[j] + (std::isfinite(sj) ? k * sj : 0.0));
          }
        }
        SvgPlot plot(id + "-" + names[p], block.name + " " + block.axes[i] + "-" + block.axes[j],
                     fitAxis(xs, block.axes[i] + " [" + block.unit + "]"),
                     fitAxis(ys, block.axes[j] + " [" + block.unit + "]"), 300, 280);
        plot.equalAspect();
        for (std::size_t k = 0; k < block.estimates.size(); ++k) {
          const BlockEstimate& e = block.estimates[k];
          if (e.value.size() <= std::max(i, j)) continue;
          Eigen::Matrix2d c;
          c << e.covariance(i, i), e.covariance(i, j), e.covariance(j, i), e.covariance(j, j);
          plot.ellipse(Eigen::Vector2d(e.value[i], e.value[j]), c, 2.0, color(k), e.label);
        }
        out += plot.render();
      }
    } else {
      std::vector<double> ys;
      for (const BlockEstimate& e : block.estimates) {
        if (e.value.size() < 1) continue;
        const double s = std::sqrt(e.covariance(0, 0));
        ys.push_back(e.value[0]);
        if (std::isfinite(s)) ys.push_back(e.value[0] - 2 * s), ys.push_back(e.value[0] + 2 * s);
      }
      Axis x_axis{0.5, static_cast<double>(block.estimates.size()) + 0.5, false, "estimate (1 first half, 2 second, 3 whole)"};
      SvgPlot plot(id, block.name, x_axis, fitAxis(ys, block.name + " [" + block.unit + "]"), 420, 240);
      for (std::size_t k = 0; k < block.estimates.size(); ++k) {
        const BlockEstimate& e = block.estimates[k];
        if (e.value.size() < 1) continue;
        plot.errorBar(static_cast<double>(k + 1), e.value[0], 2.0 * std::sqrt(e.covariance(0, 0)), color(k), e.label);
      }
      out += plot.render();
    }
    out += "</div>\n<table><tr><th>estimate</th><th>value [" + escapeHtml(block.unit) + "]</th><th>std [" +
           escapeHtml(block.unit) + "]</th></tr>\n";
    for (const BlockEstimate& e : block.estimates) {
      std::vector<double> v(e.value.data(), e.value.data() + e.value.size()), s;
      for (Eigen::Index k = 0; k < e.value.size(); ++k) s.push_back(std::sqrt(e.covariance(k, k)));
      out += "<tr><td>" + escapeHtml(e.label) + "</td><td>" + vector(v) + "</td><td>" + vector(s, 3) + "</td></tr>\n";
    }
    out += "</table>\n";
  }
  return out;
}

}  // namespace obscal::report::detail
