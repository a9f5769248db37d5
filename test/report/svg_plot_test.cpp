#include "obscal/report/svg_plot.h"

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "html_checks.h"

namespace obscal::test {
namespace {

using report::Axis;
using report::SvgPlot;

constexpr double kInf = std::numeric_limits<double>::infinity();

void expectInsideBox(const std::string& svg) {
  const std::vector<PlotBox> boxes = plots(svg);
  ASSERT_EQ(boxes.size(), 1u);
  const PlotBox& box = boxes.front();
  const std::vector<Point> points = drawnPoints(box);
  EXPECT_FALSE(points.empty());
  for (const Point& p : points) {
    EXPECT_GE(p.x, box.left - 1e-9);
    EXPECT_LE(p.x, box.right + 1e-9);
    EXPECT_GE(p.y, box.top - 1e-9);
    EXPECT_LE(p.y, box.bottom + 1e-9);
  }
}

TEST(SvgPlotTest, EveryDrawnCoordinateStaysInsideThePlotBox) {
  std::mt19937 rng(42);
  std::normal_distribution<double> noise(0.0, 3.0);
  std::vector<double> x, y;
  for (int k = 0; k < 500; ++k) x.push_back(0.1 * k), y.push_back(noise(rng));
  y[10] = kInf, y[20] = -kInf, y[30] = NAN, y[40] = 1e300;
  // Axes narrower than the data, so that clamping is exercised on every side.
  SvgPlot plot("plot-test", "t", Axis{5.0, 40.0, false, "x"}, Axis{-2.0, 2.0, false, "y"});
  plot.line(x, y, "#000", "line");
  plot.markers(x, y, "#f00", "markers");
  plot.band(-10.0, 12.0, "#ff0", "band");
  plot.horizontalLine(1e9, "#0f0", "above");
  plot.verticalLine(-1e9, "#0f0", "left of");
  plot.ellipse(Eigen::Vector2d(39.0, 1.5), Eigen::Vector2d(25.0, 4.0).asDiagonal(), 2.0, "#00f", "ellipse");
  plot.errorBar(20.0, 0.0, kInf, "#00f", "bar");
  expectInsideBox(plot.render());
}

TEST(SvgPlotTest, LogAxisDrawsInfinityAtTheTopAndNonPositiveAtTheBottom) {
  SvgPlot plot("plot-log", "log", Axis{0.0, 3.0, false, "t"}, report::fitLogAxis({0.01, 1.0}, "std"));
  plot.markers({1.0, 2.0}, {kInf, -1.0}, "#f00", "m");
  const std::string svg = plot.render();
  expectInsideBox(svg);
  const PlotBox box = plots(svg).front();
  const std::vector<Point> points = drawnPoints(box);
  ASSERT_EQ(points.size(), 2u);
  EXPECT_DOUBLE_EQ(points[0].y, box.top);
  EXPECT_DOUBLE_EQ(points[1].y, box.bottom);
  EXPECT_DOUBLE_EQ(plot.yAxis().min, 0.01);
  EXPECT_DOUBLE_EQ(plot.yAxis().max, 1.0);
}

TEST(SvgPlotTest, NanSplitsALineIntoSegments) {
  SvgPlot plot("plot-gap", "gap", Axis{0.0, 4.0, false, "x"}, Axis{0.0, 4.0, false, "y"});
  plot.line({0, 1, 2, 3, 4}, {0, 1, NAN, 3, 4}, "#000", "");
  const std::string svg = plot.render();
  const std::size_t start = svg.find("class=\"series\" d=\"");
  ASSERT_NE(start, std::string::npos);
  const std::string d = svg.substr(start + 18, svg.find('"', start + 18) - start - 18);
  EXPECT_EQ(count(d, "M"), 2u) << d;
  EXPECT_EQ(count(d, "L"), 2u) << d;
}

TEST(SvgPlotTest, EllipseHasTheCovariancesExtent) {
  // Unit pixels per data unit: box 500 x 200 px for 500 x 200 data units.
  SvgPlot plot("plot-ellipse", "e", Axis{0.0, 500.0, false, "x"}, Axis{0.0, 200.0, false, "y"},
               500.0 + SvgPlot::kMarginLeft + SvgPlot::kMarginRight, 200.0 + SvgPlot::kMarginTop + SvgPlot::kMarginBottom);
  Eigen::Matrix2d P;
  P << 400.0, 0.0, 0.0, 100.0;  // sigma 20 and 10
  plot.ellipse(Eigen::Vector2d(250.0, 100.0), P, 2.0, "#00f", "e");
  const PlotBox box = plots(plot.render()).front();
  double min_x = 1e9, max_x = -1e9, min_y = 1e9, max_y = -1e9;
  for (const Point& p : drawnPoints(box)) {
    min_x = std::min(min_x, p.x), max_x = std::max(max_x, p.x);
    min_y = std::min(min_y, p.y), max_y = std::max(max_y, p.y);
  }
  EXPECT_NEAR(max_x - min_x, 2 * 2 * 20.0, 0.2);  // +-2 sigma, 0.1 px rounding per end
  EXPECT_NEAR(max_y - min_y, 2 * 2 * 10.0, 0.2);
  EXPECT_NEAR(0.5 * (max_x + min_x), plot.toPixelX(250.0), 0.1);
  EXPECT_NEAR(0.5 * (max_y + min_y), plot.toPixelY(100.0), 0.1);
}

TEST(SvgPlotTest, DegenerateInputsStillGiveAValidPicture) {
  SvgPlot plot("plot-empty", "empty", report::fitAxis({}, "x"), report::fitAxis({5.0, 5.0}, "y"));
  EXPECT_LT(plot.xAxis().min, plot.xAxis().max);
  EXPECT_LT(plot.yAxis().min, plot.yAxis().max);
  SvgPlot bad("plot-bad", "bad", Axis{1.0, 1.0, false, "x"}, Axis{-1.0, 0.0, true, "y"});
  EXPECT_LT(bad.xAxis().min, bad.xAxis().max);
  EXPECT_GT(bad.yAxis().min, 0.0);
  bad.line({0.0, 1.0}, {NAN, NAN}, "#000", "nothing");
  const std::string svg = bad.render();
  EXPECT_EQ(svg.find("class=\"series\""), std::string::npos);  // nothing finite: no path
  EXPECT_EQ(plots(svg).size(), 1u);
}

TEST(SvgPlotTest, TextIsEscaped) {
  SvgPlot plot("plot-<id>", "<b>title</b>", Axis{0, 1, false, "x\"label"}, Axis{0, 1, false, "y"});
  plot.line({0, 1}, {0, 1}, "#000", "legend <script>");
  const std::string svg = plot.render();
  EXPECT_EQ(svg.find("<b>"), std::string::npos);
  EXPECT_EQ(svg.find("<script"), std::string::npos);
  EXPECT_NE(svg.find("legend &lt;script&gt;"), std::string::npos);
  EXPECT_NE(svg.find("x&quot;label"), std::string::npos);
}

}  // namespace
}  // namespace obscal::test
