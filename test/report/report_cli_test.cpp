// obscal_calibrate --report and obscal_degeneracy --report on the bundled sample's TUM files: a
// position sensor's report, a skipped consistency check, an unwritable report path, determinism.
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <regex>
#include <sstream>

#include <gtest/gtest.h>

#include "html_checks.h"
#include "run_command.h"

namespace obscal::test {
namespace {

namespace fs = std::filesystem;

constexpr int kExitWriteFailure = 1;
constexpr int kExitUntrusted = 3;

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class ReportCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = (fs::temp_directory_path() / ("obscal_report_cli_" + std::to_string(getpid()))).string() + "/";
    fs::create_directories(dir_);
    sample_ = OBSCAL_SAMPLE_DIR;
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string poses() const {
    return "--local '" + sample_ + "/local_poses.tum' --global '" + sample_ + "/global_poses.tum' -q -o '" + dir_ +
           "r.yaml'";
  }
  std::string dir_, sample_;
};

TEST_F(ReportCliTest, PositionSensorReportHasOnlyAPositionResidualAndNoRotationBlock) {
  // The global sensor's positions alone, as a GPS would give them ('t x y z', seconds).
  std::ifstream tum(sample_ + "/global_poses.tum");
  std::ofstream gps(dir_ + "gps.txt");
  for (std::string line; std::getline(tum, line);) {
    std::istringstream fields(line);
    std::string t, x, y, z;
    if (line.empty() || line[0] == '#' || !(fields >> t >> x >> y >> z)) continue;
    gps << t << " " << x << " " << y << " " << z << "\n";
  }
  gps.close();
  const ToolRun run = runCommand(OBSCAL_CALIBRATE_EXE, "--local '" + sample_ + "/local_poses.tum' --global-position '" +
                                                           dir_ + "gps.txt' -q -o '" + dir_ + "r.yaml' --report '" +
                                                           dir_ + "gps.html'");
  ASSERT_EQ(run.exit_code, kExitUntrusted) << run.out;  // planar: the lever arm's height
  const std::string html = readAll(dir_ + "gps.html");
  std::vector<std::string> ids;
  for (const PlotBox& p : plots(html)) ids.push_back(p.id);
  EXPECT_NE(std::find(ids.begin(), ids.end(), "plot-residual-0"), ids.end());
  EXPECT_EQ(std::find(ids.begin(), ids.end(), "plot-residual-1"), ids.end());
  EXPECT_NE(html.find("<title>Residual: position</title>"), std::string::npos);
  EXPECT_EQ(html.find("<tr><td>extrinsic_rotation</td>"), std::string::npos);
  EXPECT_NE(html.find("<strong>extrinsic_translation</strong>: unobservable, not trusted"), std::string::npos);
  EXPECT_NE(html.find("speed cross-correlation"), std::string::npos);
}

TEST_F(ReportCliTest, SkippedConsistencyCheckSaysSo) {
  const ToolRun run = runCommand(OBSCAL_CALIBRATE_EXE, poses() + " --no-consistency-check --report '" + dir_ + "a.html'");
  ASSERT_EQ(run.exit_code, kExitUntrusted) << run.out;
  const std::string html = readAll(dir_ + "a.html");
  EXPECT_NE(html.find("<section id=\"consistency\" class=\"unavailable\">\n<h2>Consistency check (split halves)</h2>\n"
                      "<p>Not available: not checked: --no-consistency-check</p>"),
            std::string::npos);
  EXPECT_NE(html.find("<section id=\"residuals\">"), std::string::npos);
}

TEST_F(ReportCliTest, GlobalSamplesInALocalGapAreLeftOutAsTheCalibratorRejectsThem) {
  // The local odometry with 2 s missing (seconds 20-22 of the 60 s sample).
  std::ifstream tum(sample_ + "/local_poses.tum");
  std::ofstream gapped(dir_ + "local_gap.tum");
  double first = -1.0;
  for (std::string line; std::getline(tum, line);) {
    std::istringstream fields(line);
    double t = 0.0;
    if (line.empty() || line[0] == '#' || !(fields >> t)) continue;
    if (first < 0.0) first = t;
    if (t - first < 20.0 || t - first > 22.0) gapped << line << "\n";
  }
  gapped.close();
  const ToolRun run = runCommand(OBSCAL_CALIBRATE_EXE, "--local '" + dir_ + "local_gap.tum' --global '" + sample_ +
                                                           "/global_poses.tum' -q -o '" + dir_ + "r.yaml' --report '" +
                                                           dir_ + "gap.html'");
  ASSERT_EQ(run.exit_code, kExitUntrusted) << run.out;
  std::smatch counted;
  const std::string result = readAll(dir_ + "r.yaml");
  ASSERT_TRUE(std::regex_search(result, counted, std::regex("rejected_in_local_gap: ([0-9]+)"))) << result;
  EXPECT_GT(std::stoi(counted[1]), 30);  // 2 s of 20 Hz
  const std::string html = readAll(dir_ + "gap.html");
  EXPECT_NE(html.find("rejected 0 and " + counted[1].str() + ")"), std::string::npos);
  // The report's own exclusion, at the final offset, differs from the calibrator's by at most the
  // one sample at each edge of the gap.
  std::smatch shown;
  ASSERT_TRUE(std::regex_search(html, shown, std::regex("and ([0-9]+) in a gap of it at the final time offset")));
  EXPECT_LE(std::abs(std::stoi(shown[1]) - std::stoi(counted[1])), 2);
  EXPECT_NE(html.find("<tr><th>gaps &gt; 0.5 s</th><td>1</td></tr>"), std::string::npos);
}

TEST_F(ReportCliTest, SpikesInTheGlobalStreamAreMarkedAsOutliers) {
  // Three global poses moved by 50 cm (100 sigma of the default noise) in x.
  std::ifstream tum(sample_ + "/global_poses.tum");
  std::ofstream spiky(dir_ + "spiky.tum");
  int n = 0;
  for (std::string line; std::getline(tum, line);) {
    std::istringstream fields(line);
    std::string t;
    double x = 0.0;
    if (line.empty() || line[0] == '#' || !(fields >> t >> x)) continue;
    std::string rest;
    std::getline(fields, rest);
    ++n;
    if (n == 300 || n == 600 || n == 900) x += 0.5;
    spiky << t << " " << std::setprecision(17) << x << rest << "\n";
  }
  spiky.close();
  const ToolRun run = runCommand(OBSCAL_CALIBRATE_EXE, "--local '" + sample_ + "/local_poses.tum' --global '" + dir_ +
                                                           "spiky.tum' -q -o '" + dir_ + "r.yaml' --report '" + dir_ +
                                                           "spiky.html'");
  ASSERT_EQ(run.exit_code, kExitUntrusted) << run.out;
  const std::string html = readAll(dir_ + "spiky.html");
  EXPECT_NE(html.find("3 outliers: "), std::string::npos);
  for (const PlotBox& box : plots(html)) {
    if (box.id != "plot-residual-1") continue;  // position
    EXPECT_EQ(count(box.body, "<circle class=\"marker\""), 3u);
    // The spikes are the largest residuals (50 cm against millimetres): their markers are at the top.
    const std::regex circle("<circle class=\"marker\" cx=\"[-0-9.]+\" cy=\"([-0-9.]+)\"");
    for (auto it = std::sregex_iterator(box.body.begin(), box.body.end(), circle); it != std::sregex_iterator(); ++it) {
      EXPECT_LT(std::stod((*it)[1]), box.top + 0.1 * (box.bottom - box.top));
    }
  }
}

TEST_F(ReportCliTest, TheSameInputGivesTheSameReport) {
  ASSERT_EQ(runCommand(OBSCAL_CALIBRATE_EXE, poses() + " --report '" + dir_ + "1.html'").exit_code, kExitUntrusted);
  ASSERT_EQ(runCommand(OBSCAL_CALIBRATE_EXE, poses() + " --report '" + dir_ + "2.html'").exit_code, kExitUntrusted);
  const std::string first = readAll(dir_ + "1.html");
  EXPECT_GT(first.size(), 10000u);
  EXPECT_EQ(first, readAll(dir_ + "2.html"));
}

TEST_F(ReportCliTest, AnUnwritableReportExitsOneAndLeavesNoFile) {
  const std::string path = dir_ + "no/such/dir/r.html";
  const ToolRun calibrate = runCommand(OBSCAL_CALIBRATE_EXE, poses() + " --report '" + path + "'");
  EXPECT_EQ(calibrate.exit_code, kExitWriteFailure) << calibrate.out;
  EXPECT_NE(calibrate.out.find("r.html"), std::string::npos) << calibrate.out;
  const ToolRun degeneracy = runCommand(OBSCAL_DEGENERACY_EXE, "--trajectory '" + sample_ + "/local_poses.tum' --report '" +
                                                                  path + "'");
  EXPECT_EQ(degeneracy.exit_code, kExitWriteFailure) << degeneracy.out;
  EXPECT_FALSE(fs::exists(path));
  // The result file and the report are written all or none: no file and no temporary is left.
  std::size_t files = 0;
  for (const auto& entry : fs::directory_iterator(dir_)) files += entry.is_regular_file() ? 1 : 0;
  EXPECT_EQ(files, 0u);
}

}  // namespace
}  // namespace obscal::test
