#include "obscal/report/html_report.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "html_checks.h"
#include "obscal/core/errors.h"
#include "sample_report.h"

namespace obscal::test {
namespace {

const char* const kSections[] = {"parameters", "trajectories", "residuals", "time-offset",
                                 "observability", "consistency", "input"};

TEST(HtmlReportTest, EverySectionAndPlotIsPresent) {
  const std::string html = report::renderHtmlReport(sampleReport());
  for (const char* id : kSections) {
    EXPECT_NE(html.find(std::string("<section id=\"") + id + "\">"), std::string::npos) << id;
  }
  std::vector<std::string> ids;
  for (const PlotBox& p : plots(html)) ids.push_back(p.id);
  for (const char* id : {"plot-top-view", "plot-height", "plot-residual-0", "plot-residual-1", "plot-time-offset",
                         "plot-observability-0", "plot-observability-1", "plot-observability-2",
                         "plot-consistency-0-xy", "plot-consistency-0-xz", "plot-consistency-0-yz",
                         "plot-consistency-1"}) {
    EXPECT_NE(std::find(ids.begin(), ids.end(), id), ids.end()) << id;
  }
  EXPECT_EQ(ids.size(), 12u);
}

TEST(HtmlReportTest, EveryPlotDrawsOnlyInsideItsBox) {
  const std::string html = report::renderHtmlReport(sampleReport());
  for (const PlotBox& box : plots(html)) {
    const std::vector<Point> points = drawnPoints(box);
    EXPECT_FALSE(points.empty()) << box.id;
    for (const Point& p : points) {
      ASSERT_TRUE(p.x >= box.left && p.x <= box.right && p.y >= box.top && p.y <= box.bottom)
          << box.id << ": (" << p.x << ", " << p.y << ")";
    }
  }
}

TEST(HtmlReportTest, OutliersAndMotionBandsAreMarked) {
  const std::string html = report::renderHtmlReport(sampleReport());
  for (const PlotBox& box : plots(html)) {
    if (box.id.rfind("plot-residual-", 0) == 0) {
      EXPECT_EQ(count(box.body, "<circle class=\"marker\""), 4u) << box.id;  // k % 300 == 150 of 1200
      EXPECT_NE(box.body.find(">outlier</text>"), std::string::npos);
    }
    if (box.id.rfind("plot-observability-", 0) == 0) {
      EXPECT_EQ(count(box.body, "<rect class=\"band\""), 3u + 6u) << box.id;  // planar x3, unknown class x6
      EXPECT_NE(box.body.find("planar (one rotation axis)"), std::string::npos);
    }
  }
  EXPECT_NE(html.find("unobservable (infinite std)"), std::string::npos);
}

TEST(HtmlReportTest, HostileStringsComeOutInert) {
  const std::string html = report::renderHtmlReport(sampleReport());
  EXPECT_TRUE(isValidUtf8(html));
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find(hostileText()), std::string::npos);
  EXPECT_EQ(html.find("onmouseover='"), std::string::npos);
  EXPECT_EQ(html.find('\x7F'), std::string::npos);
  EXPECT_GE(count(html, "&lt;script&gt;alert(&quot;pwned&quot;)&lt;/script&gt;&#39; onmouseover=&#39;x&#39;"), 15u);
}

TEST(HtmlReportTest, IsSelfContainedAndForbidsScripts) {
  const std::string html = report::renderHtmlReport(sampleReport("plain"));
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(html.find("Content-Security-Policy\" content=\"default-src 'none'; style-src 'unsafe-inline'\""),
            std::string::npos);
  // The only URL is the SVG namespace; nothing is loaded from anywhere.
  EXPECT_EQ(count(html, "http://") + count(html, "https://"), count(html, "xmlns=\"http://www.w3.org/2000/svg\""));
  for (const char* tag : {"<script", "<link", "<img", "<iframe", "<object", "src="}) {
    EXPECT_EQ(html.find(tag), std::string::npos) << tag;
  }
}

TEST(HtmlReportTest, TheUntrustedBlockAndItsReasonComeFirst) {
  const std::string html = report::renderHtmlReport(sampleReport("plain"));
  const std::size_t verdict = html.find("<div id=\"verdict\" class=\"verdict bad\">");
  ASSERT_NE(verdict, std::string::npos);
  const std::size_t end = html.find("</div>", verdict);
  const std::string box = html.substr(verdict, end - verdict);
  EXPECT_NE(box.find("<strong>extrinsic_translation</strong>: unobservable, not trusted"), std::string::npos) << box;
  EXPECT_NE(box.find("planar motion plain"), std::string::npos);
  EXPECT_NE(box.find("rotate about a second axis plain"), std::string::npos);
  EXPECT_EQ(box.find("extrinsic_rotation"), std::string::npos);  // trusted blocks are not listed
  EXPECT_LT(verdict, html.find("<section"));
}

TEST(HtmlReportTest, MissingSectionsSayWhyInsteadOfShowingPlots) {
  report::ReportData data = sampleReport("plain");
  data.time_offset.reset();
  data.time_offset_unavailable = "the search exposes no curve";
  data.consistency.reset();
  data.consistency_unavailable = "not checked: --no-consistency-check";
  data.residuals.reset();
  const std::string html = report::renderHtmlReport(data);
  EXPECT_NE(html.find("<section id=\"time-offset\" class=\"unavailable\">\n<h2>Time-offset search</h2>\n"
                      "<p>Not available: the search exposes no curve</p>"),
            std::string::npos);
  EXPECT_NE(html.find("Not available: not checked: --no-consistency-check"), std::string::npos);
  EXPECT_NE(html.find("Not available: this tool has no such data"), std::string::npos);
  std::vector<std::string> ids;
  for (const PlotBox& p : plots(html)) ids.push_back(p.id);
  EXPECT_EQ(std::find(ids.begin(), ids.end(), "plot-time-offset"), ids.end());
  EXPECT_EQ(std::find(ids.begin(), ids.end(), "plot-consistency-1"), ids.end());
}

TEST(HtmlReportTest, NumbersAreWrittenPlainly) {
  report::ReportData data = sampleReport("plain");
  data.parameters[1].unobservable_directions = {Eigen::Vector3d(-0.0, -0.0, 1.0)};
  data.parameters[1].stddev = {0.0833, 0.0826, std::numeric_limits<double>::infinity()};
  const std::string html = report::renderHtmlReport(data);
  EXPECT_NE(html.find("held at its prior along (0, 0, 1) (body frame)"), std::string::npos);
  EXPECT_NE(html.find("<td>(0.0833, 0.0826, inf) cm</td>"), std::string::npos);
}

TEST(HtmlReportTest, NoEstimateSaysSoFirst) {
  report::ReportData data;
  data.title = "t";
  data.valid = false;
  data.status = "waiting for data: no global message";
  const std::string html = report::renderHtmlReport(data);
  EXPECT_NE(html.find("No estimate could be formed.</strong> waiting for data: no global message"), std::string::npos);
  for (const char* id : kSections) EXPECT_NE(html.find(std::string("<section id=\"") + id), std::string::npos) << id;
}

TEST(HtmlReportTest, WritesAtomicallyAndFailsWithTheErrorType) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "obscal_report_write_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "report.html").string();
  report::writeHtmlReport(path, sampleReport());
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), report::renderHtmlReport(sampleReport()));
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator()), 1);
  EXPECT_THROW(report::writeHtmlReport((dir / "missing" / "report.html").string(), sampleReport()), Error);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace obscal::test
