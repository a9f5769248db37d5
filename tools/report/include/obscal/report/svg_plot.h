// Small inline-SVG plots for the HTML report: lines, markers, shaded bands, reference lines and
// covariance ellipses on linear or logarithmic axes.
//
// Contract
//   - An SvgPlot maps data coordinates to a plot box (the area inside the margins) of a
//     width x height picture. Every drawn coordinate lies inside that box: values beyond an axis
//     are clamped to the box edge (so +inf, e.g. an unobservable standard deviation, is drawn at
//     the top), a NaN ends the current line segment (a gap), and on a log axis a value <= 0 is
//     clamped to the bottom. The box is published on the <svg> element as
//     data-box="left top right bottom" (pixels) so that a test can check every path against it.
//   - Lines, ellipses and reference lines are <path> elements with absolute "M x y L x y ..." data;
//     markers are <circle> elements; bands are <rect> elements spanning the box's height.
//   - Every text (title, axis labels, legend) is HTML-escaped (html_escape.h); colours are
//     the caller's literal CSS colours (not from input).
//   - render() returns one <svg> element with an xmlns, a viewBox, a <title>, tick labels and a
//     legend of the labelled items (each label once, in order of first use).
//   - Axis ranges: fitAxis / fitLogAxis choose a range covering the finite values (with a margin);
//     an empty or constant input gives a unit range around the value. A degenerate axis passed to
//     the constructor (min >= max, non-finite, or log with min <= 0) is replaced by a valid one.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace obscal::report {

struct Axis {
  double min = 0.0;
  double max = 1.0;
  bool log = false;
  std::string label;
};

// Linear axis over the finite values of `values` (padded by 5 %), optionally including 0.
Axis fitAxis(const std::vector<double>& values, const std::string& label, bool include_zero = false);
// Log axis over the finite positive values, widened to whole decades around them.
Axis fitLogAxis(const std::vector<double>& values, const std::string& label);

class SvgPlot {
 public:
  static constexpr double kMarginLeft = 64.0;
  static constexpr double kMarginRight = 16.0;
  static constexpr double kMarginTop = 26.0;
  static constexpr double kMarginBottom = 40.0;

  SvgPlot(std::string id, std::string title, Axis x, Axis y, double width = 600.0, double height = 240.0);

  // Widens one axis so that one data unit has the same length in x and y (top views).
  void equalAspect();

  void line(const std::vector<double>& x, const std::vector<double>& y, const std::string& color,
            const std::string& label, bool dashed = false);
  void markers(const std::vector<double>& x, const std::vector<double>& y, const std::string& color,
               const std::string& label, double radius = 3.0);
  void band(double x0, double x1, const std::string& color, const std::string& label);
  void horizontalLine(double y, const std::string& color, const std::string& label);
  void verticalLine(double x, const std::string& color, const std::string& label);
  // The n_sigma contour of a 2-D Gaussian (center, 2x2 covariance), as a closed 72-point path.
  // A non-finite or non-positive-definite covariance draws only the center marker.
  void ellipse(const Eigen::Vector2d& center, const Eigen::Matrix2d& covariance, double n_sigma,
               const std::string& color, const std::string& label);
  // A vertical error bar at x from y - half to y + half, with a marker at y.
  void errorBar(double x, double y, double half, const std::string& color, const std::string& label);

  std::string render() const;

  // Pixel coordinates of a data value (clamped into the box; NaN stays NaN).
  double toPixelX(double x) const;
  double toPixelY(double y) const;
  const Axis& xAxis() const { return x_; }
  const Axis& yAxis() const { return y_; }

 private:
  struct LegendEntry {
    std::string label;
    std::string color;
    bool band = false;
  };
  void remember(const std::string& label, const std::string& color, bool band);
  double boxLeft() const { return kMarginLeft; }
  double boxRight() const { return width_ - kMarginRight; }
  double boxTop() const { return kMarginTop; }
  double boxBottom() const { return height_ - kMarginBottom; }

  std::string id_, title_;
  Axis x_, y_;
  double width_, height_;
  std::string background_;  // bands
  std::string foreground_;  // data
  std::vector<LegendEntry> legend_;
};

}  // namespace obscal::report
