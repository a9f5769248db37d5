// The demo's report (scripts/demo.sh: obscal_calibrate on the bundled planar sample) and a report
// full of hostile strings, rendered by headless Chromium: the page loads from a file URL without a
// console message, every section and plot is in the DOM, the first screen shows the unobservable
// block with its reason, and the screenshot is not blank.
// Skips when Chromium is missing, unless CI=true (then it fails): scripts/setup.sh installs it.
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "chromium.h"
#include "html_checks.h"
#include "obscal/report/html_report.h"
#include "run_command.h"
#include "sample_report.h"

namespace obscal::test {
namespace {

constexpr int kExitUntrusted = 3;

bool onCi() {
  const char* ci = std::getenv("CI");
  return ci != nullptr && std::string(ci) == "true";
}

#define REQUIRE_CHROMIUM()                                                                              \
  do {                                                                                                  \
    if (chromiumPath().empty()) {                                                                       \
      if (onCi()) FAIL() << "chromium is not installed (scripts/setup.sh installs it); required on CI"; \
      GTEST_SKIP() << "chromium is not installed (scripts/setup.sh installs Debian's chromium package)"; \
    }                                                                                                   \
  } while (false)

class ReportBrowserTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = (std::filesystem::temp_directory_path() / ("obscal_report_browser_" + std::to_string(getpid()))).string() + "/";
    std::filesystem::create_directories(dir_);
    std::ofstream(dir_ + "hostile.html") << report::renderHtmlReport(sampleReport());
    // The negative control: a page that does log to the console.
    std::ofstream(dir_ + "noisy.html") << "<!DOCTYPE html><html><head><meta charset=\"utf-8\"></head><body>"
                                          "<script>console.error('report test control')</script></body></html>";
  }
  // The demo's report, made on first use (ctest runs each test in a process of its own).
  static const ToolRun& demo() {
    if (demo_.exit_code == -1) {
      const auto start = std::chrono::steady_clock::now();
      demo_ = runCommand(OBSCAL_CALIBRATE_EXE, "--bag '" + std::string(OBSCAL_SAMPLE_DIR) +
                                                   "/simulation.bag' --local-topic /odom --global-topic /global/pose -q "
                                                   "-o '" + dir_ + "result.yaml' --report '" + dir_ + "demo.html'");
      demo_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    return demo_;
  }
  static const ToolRun& degeneracy() {
    if (degeneracy_.exit_code == -1) {
      degeneracy_ = runCommand(OBSCAL_DEGENERACY_EXE, "--sensors A --trajectory '" + std::string(OBSCAL_SAMPLE_DIR) +
                                                          "/local_poses.tum' --window-duration 10 --report '" + dir_ +
                                                          "degeneracy.html'");
    }
    return degeneracy_;
  }
  static void TearDownTestSuite() {
    if (!std::getenv("OBSCAL_KEEP_TEST_DIR")) std::filesystem::remove_all(dir_);
  }
  static std::string url(const std::string& name) { return "'file://" + dir_ + name + "'"; }

  static std::string dir_;
  static ToolRun demo_, degeneracy_;
  static double demo_seconds_;
};

std::string ReportBrowserTest::dir_;
ToolRun ReportBrowserTest::demo_, ReportBrowserTest::degeneracy_;
double ReportBrowserTest::demo_seconds_ = 0.0;

TEST_F(ReportBrowserTest, TheConsoleCheckSeesAPageThatLogs) {
  REQUIRE_CHROMIUM();
  const ChromiumRun run = runChromium("--dump-dom " + url("noisy.html"), dir_);
  ASSERT_EQ(run.exit_code, 0) << run.log;
  const std::vector<std::string> messages = consoleMessages(run.log);
  ASSERT_EQ(messages.size(), 1u) << run.log;
  EXPECT_NE(messages.front().find("report test control"), std::string::npos);
}

TEST_F(ReportBrowserTest, DemoReportLoadsWithEverySectionAndPlotAndNoConsoleMessage) {
  REQUIRE_CHROMIUM();
  ASSERT_EQ(demo().exit_code, kExitUntrusted) << demo().out;
  const std::string html = readWhole(dir_ + "demo.html");
  std::cout << "demo report: " << html.size() << " bytes, obscal_calibrate with the report " << demo_seconds_ << " s\n";
  const auto start = std::chrono::steady_clock::now();
  const ChromiumRun run = runChromium("--dump-dom " + url("demo.html"), dir_);
  std::cout << "chromium --dump-dom: "
            << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() << " s\n";
  ASSERT_EQ(run.exit_code, 0) << run.log;
  EXPECT_TRUE(consoleMessages(run.log).empty()) << run.log;
  const std::string& dom = run.out;
  for (const char* id :
       {"parameters", "trajectories", "residuals", "time-offset", "observability", "consistency", "input"}) {
    EXPECT_NE(dom.find(std::string("<section id=\"") + id + "\">"), std::string::npos) << id;
  }
  std::vector<std::string> ids;
  for (const PlotBox& box : plots(dom)) {
    ids.push_back(box.id);
    const std::vector<Point> points = drawnPoints(box);
    EXPECT_FALSE(points.empty()) << box.id;
    for (const Point& p : points) {
      ASSERT_TRUE(p.x >= box.left && p.x <= box.right && p.y >= box.top && p.y <= box.bottom) << box.id;
    }
  }
  for (const char* id : {"plot-top-view", "plot-height", "plot-residual-0", "plot-residual-1", "plot-time-offset",
                         "plot-observability-0",
                         "plot-observability-1", "plot-observability-2", "plot-consistency-0-xy",
                         "plot-consistency-1-xy", "plot-consistency-2"}) {
    EXPECT_NE(std::find(ids.begin(), ids.end(), id), ids.end()) << id;
  }
}

TEST_F(ReportBrowserTest, TheFirstScreenShowsTheUnobservableBlockAndItsReason) {
  REQUIRE_CHROMIUM();
  ASSERT_EQ(demo().exit_code, kExitUntrusted) << demo().out;
  const ChromiumRun run = runChromium("--dump-dom " + url("demo.html"), dir_);
  ASSERT_EQ(run.exit_code, 0) << run.log;
  const std::size_t header = run.out.find("<header id=\"summary\">");
  const std::size_t header_end = run.out.find("</header>");
  ASSERT_NE(header, std::string::npos);
  ASSERT_LT(header_end, run.out.find("<section"));
  const std::string first = run.out.substr(header, header_end - header);
  EXPECT_NE(first.find("<strong>extrinsic_translation</strong>: unobservable, not trusted"), std::string::npos) << first;
  EXPECT_NE(first.find("shift together along the rotation axis"), std::string::npos) << first;
  EXPECT_NE(first.find("rotate about a second axis"), std::string::npos) << first;

  // The screenshot of the first screen: not blank, and the red verdict box is on it.
  const std::string png = dir_ + "first_screen.png";
  const ChromiumRun shot = runChromium("--window-size=1280,800 --hide-scrollbars --screenshot='" + png + "' " +
                                       url("demo.html"), dir_);
  ASSERT_EQ(shot.exit_code, 0) << shot.log;
  const cv::Mat image = cv::imread(png, cv::IMREAD_COLOR);
  ASSERT_FALSE(image.empty()) << "no PNG written: " << shot.log;
  EXPECT_EQ(image.cols, 1280);
  EXPECT_EQ(image.rows, 800);
  std::size_t white = 0, verdict_box = 0;
  for (int r = 0; r < image.rows; ++r) {
    for (int c = 0; c < image.cols; ++c) {
      const cv::Vec3b p = image.at<cv::Vec3b>(r, c);  // BGR
      if (p[0] > 250 && p[1] > 250 && p[2] > 250) ++white;
      if (std::abs(p[0] - 0xe6) <= 3 && std::abs(p[1] - 0xe8) <= 3 && std::abs(p[2] - 0xfd) <= 3) ++verdict_box;
    }
  }
  const double total = static_cast<double>(image.total());
  EXPECT_LT(white / total, 0.97) << "the screenshot is (nearly) blank";
  EXPECT_GT(verdict_box / total, 0.02) << "the untrusted-verdict box is not on the first screen";
}

TEST_F(ReportBrowserTest, DegeneracyReportLoadsAndNamesTheWeakBlockFirst) {
  REQUIRE_CHROMIUM();
  ASSERT_EQ(degeneracy().exit_code, kExitUntrusted) << degeneracy().out;
  const ChromiumRun run = runChromium("--dump-dom " + url("degeneracy.html"), dir_);
  ASSERT_EQ(run.exit_code, 0) << run.log;
  EXPECT_TRUE(consoleMessages(run.log).empty()) << run.log;
  const std::string first = run.out.substr(0, run.out.find("</header>"));
  EXPECT_NE(first.find("<strong>extrinsic_translation</strong>"), std::string::npos) << first;
  EXPECT_NE(first.find("rotate about a second axis"), std::string::npos) << first;
  for (const char* id : {"residuals", "time-offset", "consistency"}) {
    EXPECT_NE(run.out.find(std::string("<section id=\"") + id + "\" class=\"unavailable\">"), std::string::npos) << id;
  }
  EXPECT_NE(run.out.find("id=\"plot-observability-0\""), std::string::npos);
}

TEST_F(ReportBrowserTest, HostileStringsStayTextInTheBrowser) {
  REQUIRE_CHROMIUM();
  const ChromiumRun run = runChromium("--dump-dom " + url("hostile.html"), dir_);
  ASSERT_EQ(run.exit_code, 0) << run.log;
  // No script ran or was even attempted (the policy would have logged a violation) ...
  EXPECT_TRUE(consoleMessages(run.log).empty()) << run.log;
  // ... the parsed document has no element from the input, and the text survived as text.
  EXPECT_EQ(run.out.find("<script"), std::string::npos);
  // Text nodes serialise '<' as &lt;, so a raw '<' ... onmouseover= can only be a real attribute.
  EXPECT_FALSE(std::regex_search(run.out, std::regex("<[a-zA-Z][^<>]*onmouseover=")));
  EXPECT_NE(run.out.find("&lt;script&gt;alert(\"pwned\")&lt;/script&gt;' onmouseover='x' &amp;amp;"), std::string::npos);
  EXPECT_TRUE(isValidUtf8(run.out));
  EXPECT_EQ(plots(run.out).size(), 12u);
}

}  // namespace
}  // namespace obscal::test
