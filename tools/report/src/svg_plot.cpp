#include "obscal/report/svg_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include <Eigen/Eigenvalues>

#include "obscal/report/html_escape.h"

namespace obscal::report {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kLegendRow = 16.0;

std::string px(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.1f", v);
  return buffer;
}

std::string tickText(double v) {
  if (std::abs(v) < 1e-12) return "0";
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.4g", v);
  return buffer;
}

Axis validAxis(Axis axis) {
  if (axis.log) {
    if (!(std::isfinite(axis.min) && axis.min > 0.0)) axis.min = 1e-3;
    if (!(std::isfinite(axis.max) && axis.max > axis.min)) axis.max = axis.min * 1e3;
  } else {
    if (!std::isfinite(axis.min)) axis.min = 0.0;
    if (!(std::isfinite(axis.max) && axis.max > axis.min)) axis.max = axis.min + 1.0;
  }
  return axis;
}

// Fraction of the way from min to max (0..1 inside the axis); NaN stays NaN.
double fraction(const Axis& axis, double v) {
  if (std::isnan(v)) return v;
  double f = 0.0;
  if (axis.log) {
    f = v <= 0.0 ? 0.0 : (std::log10(v) - std::log10(axis.min)) / (std::log10(axis.max) - std::log10(axis.min));
  } else {
    f = (v - axis.min) / (axis.max - axis.min);
  }
  if (std::isnan(f)) return 1.0;  // inf - inf on an infinite value
  return std::clamp(f, 0.0, 1.0);
}

std::vector<double> ticks(const Axis& axis) {
  std::vector<double> out;
  if (axis.log) {
    const int lo = static_cast<int>(std::ceil(std::log10(axis.min) - 1e-9));
    const int hi = static_cast<int>(std::floor(std::log10(axis.max) + 1e-9));
    for (int e = lo; e <= hi; ++e) out.push_back(std::pow(10.0, e));
    if (out.size() < 2) {
      for (int e = lo - 1; e <= hi; ++e) {
        for (double m : {2.0, 5.0}) {
          const double v = m * std::pow(10.0, e);
          if (v >= axis.min && v <= axis.max) out.push_back(v);
        }
      }
      std::sort(out.begin(), out.end());
    }
    return out;
  }
  const double range = axis.max - axis.min;
  const double raw = range / 5.0;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * magnitude;
    if (step >= raw) break;
  }
  for (double v = std::ceil(axis.min / step) * step; v <= axis.max + 1e-9 * range; v += step) out.push_back(v);
  return out;
}

}  // namespace

Axis fitAxis(const std::vector<double>& values, const std::string& label, bool include_zero) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (double v : values) {
    if (!std::isfinite(v)) continue;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  if (include_zero) lo = std::min(lo, 0.0), hi = std::max(hi, 0.0);
  Axis axis;
  axis.label = label;
  if (!std::isfinite(lo)) return axis;  // no finite value: [0, 1]
  if (hi - lo <= 1e-12 * std::max(1.0, std::abs(lo))) {
    axis.min = lo - 0.5, axis.max = hi + 0.5;
    return axis;
  }
  const double pad = 0.05 * (hi - lo);
  axis.min = (include_zero && lo == 0.0) ? 0.0 : lo - pad;
  axis.max = hi + pad;
  return axis;
}

Axis fitLogAxis(const std::vector<double>& values, const std::string& label) {
  double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
  for (double v : values) {
    if (!std::isfinite(v) || v <= 0.0) continue;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  Axis axis;
  axis.log = true;
  axis.label = label;
  if (!std::isfinite(lo)) {
    axis.min = 1e-3, axis.max = 1.0;
    return axis;
  }
  axis.min = std::pow(10.0, std::floor(std::log10(lo)));
  axis.max = std::pow(10.0, std::ceil(std::log10(hi)));
  if (axis.max <= axis.min) axis.max = axis.min * 10.0;
  return axis;
}

SvgPlot::SvgPlot(std::string id, std::string title, Axis x, Axis y, double width, double height)
    : id_(std::move(id)), title_(std::move(title)), x_(validAxis(std::move(x))), y_(validAxis(std::move(y))),
      width_(std::max(width, kMarginLeft + kMarginRight + 40.0)),
      height_(std::max(height, kMarginTop + kMarginBottom + 40.0)) {}

void SvgPlot::equalAspect() {
  if (x_.log || y_.log) return;
  const double box_w = boxRight() - boxLeft(), box_h = boxBottom() - boxTop();
  const double sx = (x_.max - x_.min) / box_w, sy = (y_.max - y_.min) / box_h;  // data units per pixel
  if (sx > sy) {
    const double c = 0.5 * (y_.min + y_.max), half = 0.5 * sx * box_h;
    y_.min = c - half, y_.max = c + half;
  } else {
    const double c = 0.5 * (x_.min + x_.max), half = 0.5 * sy * box_w;
    x_.min = c - half, x_.max = c + half;
  }
}

double SvgPlot::toPixelX(double x) const { return boxLeft() + fraction(x_, x) * (boxRight() - boxLeft()); }
double SvgPlot::toPixelY(double y) const { return boxBottom() - fraction(y_, y) * (boxBottom() - boxTop()); }

void SvgPlot::remember(const std::string& label, const std::string& color, bool band) {
  if (label.empty()) return;
  for (const LegendEntry& e : legend_) {
    if (e.label == label) return;
  }
  legend_.push_back({label, color, band});
}

void SvgPlot::line(const std::vector<double>& x, const std::vector<double>& y, const std::string& color,
                   const std::string& label, bool dashed) {
  std::ostringstream d;
  bool open = false;
  const std::size_t n = std::min(x.size(), y.size());
  for (std::size_t k = 0; k < n; ++k) {
    const double px_x = toPixelX(x[k]), px_y = toPixelY(y[k]);
    if (std::isnan(px_x) || std::isnan(px_y)) {
      open = false;
      continue;
    }
    d << (open ? " L" : (d.tellp() > 0 ? " M" : "M")) << px(px_x) << " " << px(px_y);
    open = true;
  }
  if (d.tellp() == 0) return;
  foreground_ += "<path class=\"series\" d=\"" + d.str() + "\" fill=\"none\" stroke=\"" + color +
                 "\" stroke-width=\"1.5\"" + (dashed ? " stroke-dasharray=\"5 3\"" : "") + "/>\n";
  remember(label, color, false);
}

void SvgPlot::markers(const std::vector<double>& x, const std::vector<double>& y, const std::string& color,
                      const std::string& label, double radius) {
  const std::size_t n = std::min(x.size(), y.size());
  bool any = false;
  for (std::size_t k = 0; k < n; ++k) {
    const double px_x = toPixelX(x[k]), px_y = toPixelY(y[k]);
    if (std::isnan(px_x) || std::isnan(px_y)) continue;
    foreground_ += "<circle class=\"marker\" cx=\"" + px(px_x) + "\" cy=\"" + px(px_y) + "\" r=\"" + px(radius) +
                   "\" fill=\"none\" stroke=\"" + color + "\" stroke-width=\"1.5\"/>\n";
    any = true;
  }
  if (any) remember(label, color, false);
}

void SvgPlot::band(double x0, double x1, const std::string& color, const std::string& label) {
  const double a = toPixelX(x0), b = toPixelX(x1);
  if (std::isnan(a) || std::isnan(b)) return;
  background_ += "<rect class=\"band\" x=\"" + px(std::min(a, b)) + "\" y=\"" + px(boxTop()) + "\" width=\"" +
                 px(std::abs(b - a)) + "\" height=\"" + px(boxBottom() - boxTop()) + "\" fill=\"" + color +
                 "\" fill-opacity=\"0.35\"><title>" + escapeHtml(label) + "</title></rect>\n";
  remember(label, color, true);
}

void SvgPlot::horizontalLine(double y, const std::string& color, const std::string& label) {
  const double p = toPixelY(y);
  if (std::isnan(p)) return;
  foreground_ += "<path class=\"reference\" d=\"M" + px(boxLeft()) + " " + px(p) + " L" + px(boxRight()) + " " +
                 px(p) + "\" stroke=\"" + color + "\" stroke-width=\"1.2\" stroke-dasharray=\"6 4\"/>\n";
  remember(label, color, false);
}

void SvgPlot::verticalLine(double x, const std::string& color, const std::string& label) {
  const double p = toPixelX(x);
  if (std::isnan(p)) return;
  foreground_ += "<path class=\"reference\" d=\"M" + px(p) + " " + px(boxTop()) + " L" + px(p) + " " +
                 px(boxBottom()) + "\" stroke=\"" + color + "\" stroke-width=\"1.2\" stroke-dasharray=\"6 4\"/>\n";
  remember(label, color, false);
}

void SvgPlot::ellipse(const Eigen::Vector2d& center, const Eigen::Matrix2d& covariance, double n_sigma,
                      const std::string& color, const std::string& label) {
  markers({center.x()}, {center.y()}, color, label, 2.5);
  if (!covariance.allFinite()) return;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(0.5 * (covariance + covariance.transpose()));
  if (eig.info() != Eigen::Success || !(eig.eigenvalues().minCoeff() > 0.0)) return;
  const Eigen::Matrix2d L = eig.eigenvectors() * eig.eigenvalues().cwiseSqrt().asDiagonal() * n_sigma;
  std::vector<double> xs, ys;
  for (int k = 0; k <= 72; ++k) {
    const double a = 2.0 * kPi * k / 72.0;
    const Eigen::Vector2d p = center + L * Eigen::Vector2d(std::cos(a), std::sin(a));
    xs.push_back(p.x());
    ys.push_back(p.y());
  }
  line(xs, ys, color, label);
}

void SvgPlot::errorBar(double x, double y, double half, const std::string& color, const std::string& label) {
  markers({x}, {y}, color, label, 3.0);
  if (!std::isfinite(half)) return;
  line({x, x}, {y - half, y + half}, color, label);
}

std::string SvgPlot::render() const {
  // Legend layout: entries left to right below the x-axis label, wrapping at the picture's width.
  struct Placed {
    const LegendEntry* entry;
    double x, y;
  };
  std::vector<Placed> placed;
  double cx = boxLeft(), row = 0;
  for (const LegendEntry& e : legend_) {
    const double w = 22.0 + 6.6 * static_cast<double>(e.label.size()) + 14.0;
    if (cx + w > width_ && cx > boxLeft()) cx = boxLeft(), ++row;
    placed.push_back({&e, cx, height_ + row * kLegendRow});
    cx += w;
  }
  const double total_height = height_ + (legend_.empty() ? 0.0 : (row + 1) * kLegendRow);

  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"plot\" id=\"" << escapeHtml(id_) << "\" viewBox=\"0 0 "
    << px(width_) << " " << px(total_height) << "\" width=\"" << px(width_) << "\" height=\"" << px(total_height)
    << "\" role=\"img\" data-box=\"" << px(boxLeft()) << " " << px(boxTop()) << " " << px(boxRight()) << " "
    << px(boxBottom()) << "\">\n";
  s << "<title>" << escapeHtml(title_) << "</title>\n";
  s << "<rect x=\"0\" y=\"0\" width=\"" << px(width_) << "\" height=\"" << px(total_height) << "\" fill=\"#ffffff\"/>\n";
  s << "<text class=\"plot-title\" x=\"" << px(boxLeft()) << "\" y=\"17\" font-size=\"13\" font-weight=\"bold\">"
    << escapeHtml(title_) << "</text>\n";
  s << background_;
  // Grid and tick labels.
  for (double t : ticks(x_)) {
    const double p = toPixelX(t);
    s << "<path class=\"grid\" d=\"M" << px(p) << " " << px(boxTop()) << " L" << px(p) << " " << px(boxBottom())
      << "\" stroke=\"#e0e0e0\"/>\n";
    s << "<text x=\"" << px(p) << "\" y=\"" << px(boxBottom() + 14) << "\" font-size=\"10\" text-anchor=\"middle\">"
      << tickText(t) << "</text>\n";
  }
  for (double t : ticks(y_)) {
    const double p = toPixelY(t);
    s << "<path class=\"grid\" d=\"M" << px(boxLeft()) << " " << px(p) << " L" << px(boxRight()) << " " << px(p)
      << "\" stroke=\"#e0e0e0\"/>\n";
    s << "<text x=\"" << px(boxLeft() - 4) << "\" y=\"" << px(p + 3) << "\" font-size=\"10\" text-anchor=\"end\">"
      << tickText(t) << "</text>\n";
  }
  s << foreground_;
  s << "<rect class=\"frame\" x=\"" << px(boxLeft()) << "\" y=\"" << px(boxTop()) << "\" width=\""
    << px(boxRight() - boxLeft()) << "\" height=\"" << px(boxBottom() - boxTop())
    << "\" fill=\"none\" stroke=\"#404040\"/>\n";
  s << "<text x=\"" << px(0.5 * (boxLeft() + boxRight())) << "\" y=\"" << px(boxBottom() + 30)
    << "\" font-size=\"11\" text-anchor=\"middle\">" << escapeHtml(x_.label) << "</text>\n";
  s << "<text font-size=\"11\" text-anchor=\"middle\" transform=\"translate(13 " << px(0.5 * (boxTop() + boxBottom()))
    << ") rotate(-90)\">" << escapeHtml(y_.label) << "</text>\n";
  for (const Placed& p : placed) {
    if (p.entry->band) {
      s << "<rect x=\"" << px(p.x) << "\" y=\"" << px(p.y + 3) << "\" width=\"16\" height=\"10\" fill=\""
        << p.entry->color << "\" fill-opacity=\"0.35\"/>\n";
    } else {
      s << "<rect x=\"" << px(p.x) << "\" y=\"" << px(p.y + 7) << "\" width=\"16\" height=\"3\" fill=\""
        << p.entry->color << "\"/>\n";
    }
    s << "<text class=\"legend\" x=\"" << px(p.x + 22) << "\" y=\"" << px(p.y + 12) << "\" font-size=\"11\">"
      << escapeHtml(p.entry->label) << "</text>\n";
  }
  s << "</svg>\n";
  return s.str();
}

}  // namespace obscal::report
