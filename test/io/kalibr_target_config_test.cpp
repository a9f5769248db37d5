// The Kalibr target reader on Kalibr's own example files (AprilGrid, checkerboard), on broken
// files (each error names the file, the line and the key), and the writer's exact round trip.
#include "obscal/io/kalibr_target_config.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "reader_test_helpers.h"
#include "unique_temp_path.h"

namespace obscal::io {
namespace {

using test::inputErrorOf;
using test::withLine;

// Kalibr's wiki examples (Calibration-targets), comments and quoting as users copy them.
const char* const kAprilGrid =
    "target_type: 'aprilgrid' #gridtype\n"
    "tagCols: 6               #number of apriltags\n"
    "tagRows: 6               #number of apriltags\n"
    "tagSize: 0.088           #size of apriltag, edge to edge [m]\n"
    "tagSpacing: 0.3          #ratio of space between tags to tagSize\n"
    "codeOffset: 0            #code offset for the first tag in the aprilboard\n";
const char* const kCheckerboard =
    "target_type: 'checkerboard' #gridtype\n"
    "targetCols: 6               #number of internal chessboard corners\n"
    "targetRows: 7               #number of internal chessboard corners\n"
    "rowSpacingMeters: 0.06      #size of one chessboard square [m]\n"
    "colSpacingMeters: 0.05      #size of one chessboard square [m]\n";

std::string errorOfText(const std::string& text) {
  return inputErrorOf([&] { parseKalibrTargetConfig(text, "target.yaml"); });
}

// `text` with the line starting with `key` replaced by `replacement` (empty: removed).

TEST(KalibrTargetConfigTest, ReadsKalibrsAprilGridExample) {
  const CalibrationTarget t = parseKalibrTargetConfig(kAprilGrid, "target.yaml");
  ASSERT_EQ(t.kind(), TargetKind::kAprilGrid);
  EXPECT_EQ(t.aprilGridParameters().tag_cols, 6);
  EXPECT_EQ(t.aprilGridParameters().tag_rows, 6);
  EXPECT_EQ(t.aprilGridParameters().tag_size_m, 0.088);
  EXPECT_EQ(t.aprilGridParameters().tag_spacing, 0.3);
  EXPECT_EQ(t.cornerCount(), 144);
  // Corner 3 is the second tag's right corner: (1 + 0.3) 0.088 + 0.088 along x.
  EXPECT_DOUBLE_EQ(t.corner(3).x(), 1.3 * 0.088 + 0.088);
}

TEST(KalibrTargetConfigTest, ReadsKalibrsCheckerboardExample) {
  const CalibrationTarget t = parseKalibrTargetConfig(kCheckerboard, "target.yaml");
  ASSERT_EQ(t.kind(), TargetKind::kCheckerboard);
  EXPECT_EQ(t.checkerboardParameters().corner_cols, 6);
  EXPECT_EQ(t.checkerboardParameters().corner_rows, 7);
  EXPECT_EQ(t.checkerboardParameters().row_spacing_m, 0.06);
  EXPECT_EQ(t.checkerboardParameters().col_spacing_m, 0.05);
  EXPECT_EQ(t.cornerCount(), 42);
  EXPECT_DOUBLE_EQ(t.corner(41).x(), 5 * 0.05);
  EXPECT_DOUBLE_EQ(t.corner(41).y(), 6 * 0.06);
  // The OpenCV-style first line that OpenVINS' files carry.
  EXPECT_EQ(parseKalibrTargetConfig(std::string("%YAML:1.0\n") + kCheckerboard, "t").cornerCount(), 42);
}

TEST(KalibrTargetConfigTest, WriterRoundTripsEveryNumberExactly) {
  const double awkward_size = 0.1 + 0.2;  // 0.30000000000000004: needs all 17 digits
  const double awkward_spacing = 1.0 / 3.0;
  const std::string path = obscal::test::uniqueTempPath("target.yaml");
  for (const CalibrationTarget& written :
       {CalibrationTarget::aprilGrid({7, 5, awkward_size, awkward_spacing}),
        CalibrationTarget::checkerboard({9, 4, awkward_spacing, 2.5e-5})}) {
    writeKalibrTargetConfig(path, written);
    const CalibrationTarget read = readKalibrTargetConfig(path);
    ASSERT_EQ(read.kind(), written.kind());
    EXPECT_EQ(read.corners(), written.corners());
    if (read.kind() == TargetKind::kAprilGrid) {
      EXPECT_EQ(read.aprilGridParameters().tag_size_m, awkward_size);
      EXPECT_EQ(read.aprilGridParameters().tag_spacing, awkward_spacing);
      EXPECT_EQ(read.aprilGridParameters().tag_cols, 7);
      EXPECT_EQ(read.aprilGridParameters().tag_rows, 5);
    } else {
      EXPECT_EQ(read.checkerboardParameters().row_spacing_m, awkward_spacing);
      EXPECT_EQ(read.checkerboardParameters().col_spacing_m, 2.5e-5);
    }
    // Kalibr's key names, as yaml-cpp (and so any YAML reader) sees them.
    const YAML::Node file = YAML::LoadFile(path);
    EXPECT_EQ(file["target_type"].as<std::string>(), kalibrName(written.kind()));
    EXPECT_TRUE(file[read.kind() == TargetKind::kAprilGrid ? "tagSpacing" : "colSpacingMeters"]);
  }
  // Atomic: no temporary file is left beside the output.
  for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(path).parent_path())) {
    EXPECT_EQ(entry.path().string().find(path + ".tmp"), std::string::npos) << entry.path();
  }
  std::filesystem::remove(path);
}

TEST(KalibrTargetConfigTest, CountsMustBeIntegers) {
  EXPECT_NE(errorOfText(withLine(kAprilGrid, "tagCols", "tagCols: 6.0")).find("target.yaml:2: 'tagCols' is '6.0', not an integer"),
            std::string::npos)
      << errorOfText(withLine(kAprilGrid, "tagCols", "tagCols: 6.0"));
  EXPECT_NE(errorOfText(withLine(kCheckerboard, "targetRows", "targetRows: 7.5")).find("target.yaml:3: 'targetRows' is '7.5'"),
            std::string::npos);
  EXPECT_NE(errorOfText(withLine(kCheckerboard, "targetCols", "targetCols: six")).find("'targetCols' is 'six', not an integer"),
            std::string::npos);
}

TEST(KalibrTargetConfigTest, ErrorsNameTheFileTheLineAndTheKey) {
  struct Case {
    std::string text;
    std::string expected;
  };
  for (const Case& c : {
           Case{withLine(kAprilGrid, "target_type", "target_type: 'apriltag'"),
                "target.yaml:1: 'target_type' is 'apriltag', not one of the accepted 'aprilgrid', 'checkerboard'"},
           Case{withLine(kCheckerboard, "target_type", "target_type: circlegrid"),
                "target.yaml:1: 'target_type' 'circlegrid' is not supported"},
           Case{withLine(kAprilGrid, "target_type", ""), "target.yaml: missing key 'target_type'"},
           Case{withLine(kAprilGrid, "tagSize", ""), "target.yaml: missing key 'tagSize'"},
           Case{withLine(kAprilGrid, "tagSize", "tagSize: -0.088"), "target.yaml:4: 'tagSize' must be > 0, is '-0.088'"},
           Case{withLine(kAprilGrid, "tagSize", "tagSize: .nan"), "target.yaml:4: 'tagSize' is '.nan', not a finite number"},
           Case{withLine(kAprilGrid, "tagSpacing", "tagSpacing: -0.3"), "target.yaml:5: 'tagSpacing' must be >= 0"},
           Case{withLine(kAprilGrid, "tagCols", "tagCols: 0"), "target.yaml:2: 'tagCols' is 0, must be in [1, 587]"},
           Case{withLine(withLine(kAprilGrid, "tagCols", "tagCols: 30"), "tagRows", "tagRows: 30"),
                "target.yaml:3: 'tagCols' x 'tagRows' = 900 tags, more than the 587 distinct codes of tag36h11"},
           Case{withLine(kAprilGrid, "codeOffset", "codeOffset: 36"), "target.yaml:6: 'codeOffset' '36' is not supported"},
           Case{withLine(kCheckerboard, "targetCols", "targetCols: 1"), "target.yaml:2: 'targetCols' is 1, must be in [2, 1000]"},
           Case{withLine(kCheckerboard, "rowSpacingMeters", "rowSpacingMeters: [0.06]"),
                "target.yaml:4: 'rowSpacingMeters' must be a number"},
           Case{"tagCols: [6\n", "target.yaml:2: not valid YAML"},
           Case{"- aprilgrid\n", "target.yaml: expected a YAML map of target parameters"},
       }) {
    const std::string e = errorOfText(c.text);
    EXPECT_NE(e.find(c.expected), std::string::npos) << "expected '" << c.expected << "' in: " << e;
  }
}

// Every prefix of a valid file is read or refused with InputError, never another exception.
TEST(KalibrTargetConfigTest, EveryTruncationIsReadOrRefused) {
  for (const std::string text : {kAprilGrid, kCheckerboard}) {
    for (std::size_t n = 0; n <= text.size(); ++n) {
      try {
        parseKalibrTargetConfig(text.substr(0, n), "cut.yaml");
      } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("cut.yaml", 0), 0u) << e.what();
      }
    }
  }
}

TEST(KalibrTargetConfigTest, MissingFileAndDirectoryAreNamed) {
  EXPECT_NE(inputErrorOf([] { readKalibrTargetConfig("/nonexistent/target.yaml"); }).find("/nonexistent/target.yaml: cannot open"),
            std::string::npos);
  EXPECT_NE(inputErrorOf([] { readKalibrTargetConfig(::testing::TempDir()); }).find("is a directory"), std::string::npos);
}

}  // namespace
}  // namespace obscal::io
