// One vocabulary on the command line (docs/naming.md, "Command line"): every tool's --help lists the
// shared options with the same names and units, and their defaults are the engine's option structs
// (read here from the structs, never restated).
#include <cmath>
#include <map>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "obscal/calib/calibrator_options.h"
#include "obscal/observability/degeneracy_check.h"
#include "run_command.h"

namespace obscal::test {
namespace {

constexpr double kDegreesPerRadian = 180.0 / 3.14159265358979323846;

struct HelpEntry {
  std::string default_text;  // after '=' in CLI11's type column (or the ROS node's "= value"); empty: none
  std::string description;   // with CLI11's type column before it
};

// The options of a --help text by long name. CLI11 prints "  [-x,]--name TYPE[=DEFAULT]  description"
// (TYPE may hold spaces, "INT in [4 - 100000]"; the description may start after one space when the
// column is full, and continue on the following, deeper indented lines); obscal_ros_node prints
// "  ~name[ = DEFAULT]" with the description below, and its names are mapped back to --name.
std::map<std::string, HelpEntry> parseHelp(const std::string& help) {
  static const std::regex cli11(R"(^  (?:-[A-Za-z],)?(--[a-z0-9-]+)(.*)$)");
  static const std::regex ros(R"(^  ~([a-z0-9_]+)(?: = (.*))?$)");
  static const std::regex default_value(R"(=([^ ]+))");
  std::map<std::string, HelpEntry> entries;
  HelpEntry* current = nullptr;
  std::istringstream lines(help);
  for (std::string line; std::getline(lines, line);) {
    std::smatch m;
    if (std::regex_match(line, m, cli11)) {
      const std::string rest = m[2];
      const std::string type_column = rest.substr(0, rest.find("  ", 1));
      current = &entries[m[1]];
      std::smatch d;
      current->default_text = std::regex_search(type_column, d, default_value) ? std::string(d[1]) : "";
      current->description = rest;
    } else if (std::regex_match(line, m, ros)) {
      std::string name = m[1];
      for (char& c : name) c = c == '_' ? '-' : c;
      current = &entries["--" + name];
      current->default_text = m[2];
    } else if (current != nullptr && line.rfind("      ", 0) == 0) {
      current->description += " " + line.substr(line.find_first_not_of(' '));
    } else {
      current = nullptr;
    }
  }
  return entries;
}

// The numbers of a default: "0.5" -> {0.5}, "[-5,5]" -> {-5, 5}.
std::vector<double> numbers(const std::string& text) {
  std::vector<double> values;
  std::string cleaned = text;
  for (char& c : cleaned) c = (c == '[' || c == ']' || c == ',') ? ' ' : c;
  std::istringstream in(cleaned);
  for (double v = 0.0; in >> v;) values.push_back(v);
  return values;
}

struct Tool {
  std::string name;
  std::string executable;
  std::map<std::string, HelpEntry> options;
};

std::vector<Tool> tools() {
  std::vector<Tool> all = {{"obscal_calibrate", OBSCAL_CALIBRATE_EXE, {}},
                           {"obscal_degeneracy", OBSCAL_DEGENERACY_EXE, {}},
                           {"obscal_simulate", OBSCAL_SIMULATE_EXE, {}}};
#ifdef OBSCAL_LCM_LIVE_EXE
  all.push_back({"obscal_lcm_live", OBSCAL_LCM_LIVE_EXE, {}});
#endif
#ifdef OBSCAL_ROS_NODE_EXE
  all.push_back({"obscal_ros_node", OBSCAL_ROS_NODE_EXE, {}});
#endif
  for (Tool& tool : all) {
    const ToolRun run = runCommand(tool.executable, "--help");
    EXPECT_EQ(run.exit_code, 0) << tool.name << ": " << run.out;
    tool.options = parseHelp(run.out);
  }
  return all;
}

const Tool& find(const std::vector<Tool>& all, const std::string& name) {
  for (const Tool& tool : all) {
    if (tool.name == name) return tool;
  }
  throw std::runtime_error(name + " was not run");
}

// `option` is listed by `tool`, with `expected` as its default (relative 1e-9).
void expectDefault(const Tool& tool, const std::string& option, const std::vector<double>& expected) {
  const auto it = tool.options.find(option);
  ASSERT_NE(it, tool.options.end()) << tool.name << " --help does not list " << option;
  const std::vector<double> shown = numbers(it->second.default_text);
  ASSERT_EQ(shown.size(), expected.size()) << tool.name << " " << option << " shows '" << it->second.default_text << "'";
  for (std::size_t i = 0; i < shown.size(); ++i) {
    EXPECT_NEAR(shown[i], expected[i], 1e-9 * std::abs(expected[i])) << tool.name << " " << option;
  }
}

// A noise level the calibrating tools estimate: no default, the fixed level in the description.
void expectEstimatedNoise(const Tool& tool, const std::string& option, double fixed_level) {
  const auto it = tool.options.find(option);
  ASSERT_NE(it, tool.options.end()) << tool.name << " --help does not list " << option;
  EXPECT_TRUE(it->second.default_text.empty()) << tool.name << " " << option;
  static const std::regex fixed(R"(default: estimated from the data \(([^ ]+) when another noise level is given\))");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(it->second.description, m, fixed)) << tool.name << " " << option << ": "
                                                                    << it->second.description;
  EXPECT_NEAR(std::stod(m[1]), fixed_level, 1e-9 * fixed_level) << tool.name << " " << option;
}

void expectListed(const Tool& tool, const std::vector<std::string>& options) {
  for (const std::string& option : options) {
    EXPECT_TRUE(tool.options.count(option)) << tool.name << " --help does not list " << option;
  }
}

class CliVocabularyTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { tools_ = new std::vector<Tool>(tools()); }
  static void TearDownTestSuite() { delete tools_; }
  static std::vector<Tool>* tools_;
};
std::vector<Tool>* CliVocabularyTest::tools_ = nullptr;

TEST_F(CliVocabularyTest, CalibratingToolsShowTheCalibratorsDefaults) {
  const CalibratorOptions engine;
  std::vector<std::string> calibrating = {"obscal_calibrate"};
#ifdef OBSCAL_LCM_LIVE_EXE
  calibrating.push_back("obscal_lcm_live");
#endif
#ifdef OBSCAL_ROS_NODE_EXE
  calibrating.push_back("obscal_ros_node");
#endif
  for (const std::string& name : calibrating) {
    const Tool& tool = find(*tools_, name);
    expectDefault(tool, "--rotation-tolerance-deg", {engine.tolerances.rotation_rad * kDegreesPerRadian});
    expectDefault(tool, "--translation-tolerance-m", {engine.tolerances.translation_m});
    expectDefault(tool, "--time-offset-tolerance-s", {engine.tolerances.time_s});
    expectDefault(tool, "--time-offset-search", {engine.time_offset_search_min_s, engine.time_offset_search_max_s});
    expectDefault(tool, "--window", {static_cast<double>(engine.window_keyframes)});
    expectDefault(tool, "--max-iterations", {static_cast<double>(engine.max_iterations)});
    expectEstimatedNoise(tool, "--local-rotation-noise", engine.local_rotation_noise_rad_per_sqrt_s);
    expectEstimatedNoise(tool, "--local-translation-noise", engine.local_translation_noise_m_per_sqrt_s);
    expectEstimatedNoise(tool, "--global-rotation-noise", engine.global_rotation_noise_rad);
    expectEstimatedNoise(tool, "--global-translation-noise", engine.global_translation_noise_m);
    expectListed(tool, {"--initial-extrinsic", "--initial-time-offset", "--wide-time-offset-search",
                        "--no-initialisation"});
  }
}

// --images: the corner noise is the engine's TargetCamera default (a TargetCamera needs a camera and a
// target, any valid ones).
TEST_F(CliVocabularyTest, CalibrateShowsTheTargetCamerasPixelNoise) {
  const TargetCamera engine{PinholeCamera(DistortionModel::kNone, {1.0, 1.0, 0.0, 0.0}, {}),
                            CalibrationTarget::checkerboard({2, 3, 1.0, 1.0})};
  const Tool& tool = find(*tools_, "obscal_calibrate");
  expectDefault(tool, "--pixel-noise", {engine.pixel_sigma_px});
  expectListed(tool, {"--images", "--image-topic", "--target", "--camchain", "--camera", "--camchain-out",
                      "--detection-cache"});
}

TEST_F(CliVocabularyTest, DegeneracyShowsTheDegeneracyChecksDefaults) {
  const DegeneracyOptions engine;
  const Tool& tool = find(*tools_, "obscal_degeneracy");
  expectDefault(tool, "--rotation-tolerance-deg", {engine.tolerances.rotation_rad * kDegreesPerRadian});
  expectDefault(tool, "--translation-tolerance-m", {engine.tolerances.translation_m});
  expectDefault(tool, "--time-offset-tolerance-s", {engine.tolerances.time_s});
  expectDefault(tool, "--global-rotation-noise", {engine.pose_noise.rotation_rad});
  expectDefault(tool, "--global-translation-noise", {engine.pose_noise.position_m});
  expectDefault(tool, "--data-precision", {engine.rank.data_precision});
  expectDefault(tool, "--pixel-noise", {engine.camera.pixel_sigma});
  expectDefault(tool, "--focal-px", {engine.camera.focal_px});
  expectDefault(tool, "--landmarks", {static_cast<double>(engine.scene.landmark_count)});
  expectListed(tool, {"--initial-extrinsic", "--initial-time-offset", "--sensors"});
}

// A shared name has one unit wherever it appears, and every tool with a --config means a YAML file.
TEST_F(CliVocabularyTest, SharedNamesHaveOneUnitInEveryTool) {
  const std::map<std::string, std::string> units = {
      {"--rotation-tolerance-deg", ", deg"},          {"--translation-tolerance-m", ", m"},
      {"--time-offset-tolerance-s", ", s"},           {"--time-offset-search", ", s"},
      {"--initial-time-offset", ", s"},               {"--local-rotation-noise", ", rad/sqrt(s)"},
      {"--local-translation-noise", ", m/sqrt(s)"},   {"--global-rotation-noise", ", rad"},
      {"--global-translation-noise", ", m"},          {"--window", "keyframes"},
      {"--pixel-noise", ", px"},                      {"--config", "YAML file"}};
  std::map<std::string, int> tools_listing;
  for (const Tool& tool : *tools_) {
    for (const auto& [option, entry] : tool.options) {
      const auto unit = units.find(option);
      if (unit == units.end()) continue;
      ++tools_listing[option];
      EXPECT_NE(entry.description.find(unit->second), std::string::npos)
          << tool.name << " " << option << " does not say '" << unit->second << "': " << entry.description;
    }
  }
  // The vocabulary is shared: each of these names is listed by at least two tools.
  for (const auto& [option, unit] : units) EXPECT_GE(tools_listing[option], 2) << option;
}

TEST_F(CliVocabularyTest, NoHelpShowsAnOldSpelling) {
  for (const Tool& tool : *tools_) {
    for (const auto& [option, entry] : tool.options) {
      for (const char* old : {"--tol-", "--sigma-", "-sigma", "-rot-", "-pos-"}) {
        EXPECT_EQ(option.find(old), std::string::npos) << tool.name << " lists " << option;
      }
    }
  }
}

}  // namespace
}  // namespace obscal::test
