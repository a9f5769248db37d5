// Regression tests of issue 11: inputs that crashed or misled the tools (a corrupted bag, a stray
// stamp, an absurd coordinate, malformed configs, bytes that broke the outputs, stamps near the
// int64 limit) now end in a message naming the file and line and a defined exit code, and outputs
// always parse. Each corrupt input is made here from the simulated data set.
#include <sys/stat.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "process_directory.h"
#include "result_file.h"
#include "simulated_data_set.h"
#include "tool_run.h"

namespace obscal::test {
namespace {

std::vector<std::string> linesOf(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string writeText(const std::string& name, const std::string& text) {
  const std::string path = processDirectory() + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::string writeLines(const std::string& name, const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += line + "\n";
  return writeText(name, text);
}

std::string bytesOf(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::string localTum() { return generalMotionDataSet().local_tum; }
std::string globalTum() { return generalMotionDataSet().global_tum; }

// A YAML or JSON file that a strict parser (PyYAML, Python's json) reads; a raw 0x7F byte or invalid
// UTF-8 makes it fail.
bool parsesStrictly(const std::string& path, bool json) {
  const std::string loader = json ? "import json,sys; json.load(open(sys.argv[1], encoding='utf-8'))"
                                  : "import yaml,sys; yaml.safe_load(open(sys.argv[1], encoding='utf-8'))";
  return runCommand("python3", "-c \"" + loader + "\" '" + path + "'").exit_code == 0;
}

TEST(HardeningTest, CorruptedBagExitsTwoNamingTheFileOnEveryRunOfBothTools) {
  std::string bytes = bytesOf(generalMotionDataSet().bag);
  // The record after the bag header: its header length set far past the end of the file.
  std::uint32_t header_length = 0, data_length = 0;
  std::memcpy(&header_length, bytes.data() + 13, 4);
  std::memcpy(&data_length, bytes.data() + 17 + header_length, 4);
  const std::size_t second_record = 13 + 8 + header_length + data_length;
  ASSERT_LT(second_record + 4, bytes.size());
  const std::uint32_t huge = 0x7ffffff0u;
  std::memcpy(&bytes[second_record], &huge, 4);
  const std::string bag = writeText("corrupted_header.bag", bytes);
  const std::string output = processDirectory() + "corrupted.yaml";
  const std::string arguments = "--bag " + bag + " --local-topic /odom --global-topic /global/pose -q -o " + output;
  const ToolRun first = runCalibrate(arguments);
  EXPECT_EQ(first.exit_code, 2) << first.out;
  EXPECT_NE(first.out.find(bag), std::string::npos) << first.out;
  EXPECT_NE(first.out.find("corrupted ROS bag"), std::string::npos) << first.out;
  const ToolRun second = runCalibrate(arguments);
  EXPECT_EQ(second.exit_code, first.exit_code);
  EXPECT_EQ(second.out, first.out);
  EXPECT_FALSE(exists(output));

  const ToolRun degeneracy = runCommand(OBSCAL_DEGENERACY_EXE, "--bag " + bag + " --topic /odom");
  EXPECT_EQ(degeneracy.exit_code, 2) << degeneracy.out;
  EXPECT_NE(degeneracy.out.find("corrupted ROS bag"), std::string::npos) << degeneracy.out;
}

TEST(HardeningTest, StrayStampIsNamedAndSkippedWithSkipInvalid) {
  std::vector<std::string> lines = linesOf(localTum());
  lines.insert(lines.begin() + 10, "1.0 0 0 0 0 0 0 1");  // the rest is at 1.7e9 s
  const std::string stray = writeLines("stray.tum", lines);
  const std::string output = processDirectory() + "stray.json";
  const ToolRun refused = runCalibrate("--local " + stray + " --global " + globalTum() + " -q --json -o " + output);
  EXPECT_EQ(refused.exit_code, 2) << refused.out;
  EXPECT_NE(refused.out.find(stray + ":11: stray stamp 1.000 s"), std::string::npos) << refused.out;
  EXPECT_FALSE(exists(output));

  const ToolRun skipped =
      runCalibrate("--local " + stray + " --global " + globalTum() + " --skip-invalid -q --json -o " + output);
  ASSERT_EQ(skipped.exit_code, 0) << skipped.out;
  const nlohmann::json local = readJson(output).at("input").at("local");
  EXPECT_EQ(local.at("rejected").at("invalid").get<int>(), 1);
  EXPECT_EQ(local.at("first_issues").at(0).at("line").get<int>(), 11);
  EXPECT_LT(local.at("duration_s").get<double>(), 31.0);
}

TEST(HardeningTest, AbsurdCoordinateIsRejectedWithFileAndLine) {
  std::vector<std::string> lines = linesOf(localTum());
  std::string& line = lines[49];
  const std::size_t y_begin = line.find(' ', line.find(' ') + 1) + 1;
  line.replace(y_begin, line.find(' ', y_begin) - y_begin, "-1.2e306");
  const std::string absurd = writeLines("absurd.tum", lines);
  const ToolRun run = runCalibrate("--local " + absurd + " --global " + globalTum() + " -q -o " +
                                   processDirectory() + "absurd.yaml");
  EXPECT_EQ(run.exit_code, 2) << run.out;
  EXPECT_NE(run.out.find(absurd + ":50: field 3 (y) '-1.2e306' m is physically implausible"), std::string::npos)
      << run.out;
}

TEST(HardeningTest, ConfigWithNestedListOrMapAsKeyExitsTwoWithAMessage) {
  for (const std::string& text : {std::string("local: [[a, b], c]\n"), std::string("? {a: 1}\n: x\n"),
                                  std::string("local: {nested: map}\n")}) {
    const std::string config = writeText("malformed.yaml", text);
    const ToolRun run = runCalibrate("--config " + config);
    EXPECT_EQ(run.exit_code, 2) << text << run.out;
    EXPECT_EQ(run.out.find("terminate"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("config"), std::string::npos) << run.out;
  }
}

TEST(HardeningTest, ControlBytesAndInvalidUtf8FromInputStillGiveParsableOutputs) {
  std::vector<std::string> lines = linesOf(localTum());
  lines[40] += "\x7f";        // a DEL byte: echoed in first_issues
  lines[60] += " \xff\xfe";   // invalid UTF-8
  // The path itself carries invalid UTF-8 too (it is echoed as the input's source).
  const std::string local = writeLines("odd_\xff_name.tum", lines);
  for (const bool json : {false, true}) {
    const std::string output = processDirectory() + (json ? "odd.json" : "odd.yaml");
    const ToolRun run = runCalibrate("--local '" + local + "' --global " + globalTum() + " --skip-invalid -q -o " +
                                     output + (json ? " --json" : ""));
    ASSERT_EQ(run.exit_code, 0) << run.out;
    EXPECT_TRUE(parsesStrictly(output, json)) << bytesOf(output).substr(0, 4000);
    EXPECT_EQ(bytesOf(output).find('\x7f'), std::string::npos);
    EXPECT_NE(bytesOf(output).find("\\\\x7f"), std::string::npos) << "the DEL byte is shown escaped";
  }
}

TEST(HardeningTest, StampsNearTheInt64LimitAndInfiniteSearchRangesAreRefused) {
  std::vector<std::string> lines = linesOf(globalTum());
  for (std::string& line : lines) line.replace(0, line.find(' '), "9200000000" + line.substr(line.find('.'), line.find(' ') - line.find('.')));
  const std::string late = writeLines("int64_limit.tum", lines);
  const ToolRun run = runCalibrate("--local " + localTum() + " --global " + late + " -q -o " + processDirectory() + "l.yaml");
  EXPECT_EQ(run.exit_code, 2) << run.out;
  EXPECT_NE(run.out.find(late + ":1: timestamp '9200000000"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("plausible range"), std::string::npos) << run.out;

  const ToolRun infinite = runCalibrate("--local " + localTum() + " --global " + globalTum() +
                                        " --time-offset-search -inf inf -q -o " + processDirectory() + "i.yaml");
  EXPECT_EQ(infinite.exit_code, 2) << infinite.out;
  EXPECT_NE(infinite.out.find("--time-offset-search"), std::string::npos) << infinite.out;
}

TEST(HardeningTest, NanosecondStampsInTumSayWhatWasExpected) {
  std::vector<std::string> lines = linesOf(localTum());
  for (std::string& line : lines) {
    const std::string stamp = line.substr(0, line.find(' '));
    const std::string ns = stamp.substr(0, stamp.find('.')) + stamp.substr(stamp.find('.') + 1);
    line.replace(0, stamp.size(), ns);
  }
  const std::string file = writeLines("nanoseconds.tum", lines);
  const ToolRun run = runCalibrate("--local " + file + " --global " + globalTum() + " -q -o " + processDirectory() + "n.yaml");
  EXPECT_EQ(run.exit_code, 2) << run.out;
  EXPECT_NE(run.out.find(file + ":1:"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("looks like nanoseconds"), std::string::npos) << run.out;
}

TEST(HardeningTest, OutputEqualToAnInputIsRefusedAndTheInputKept) {
  const std::string copy = processDirectory() + "input_copy.tum";
  std::filesystem::copy_file(localTum(), copy, std::filesystem::copy_options::overwrite_existing);
  const std::string before = bytesOf(copy);
  const ToolRun run = runCalibrate("--local " + copy + " --global " + globalTum() + " -q -o " + copy);
  EXPECT_EQ(run.exit_code, 2) << run.out;
  EXPECT_NE(run.out.find("is an input file"), std::string::npos) << run.out;
  EXPECT_EQ(bytesOf(copy), before);
  const ToolRun launch = runCalibrate("--local " + copy + " --global " + globalTum() + " -q -o " +
                                      processDirectory() + "o.yaml --launch " + globalTum());
  EXPECT_EQ(launch.exit_code, 2) << launch.out;
}

TEST(HardeningTest, UnwritableLaunchLeavesTheOldResultUntouched) {
  const std::string output = writeText("old_result.yaml", "old: result\n");
  const ToolRun run = runCalibrate("--local " + localTum() + " --global " + globalTum() + " -q -o " + output +
                                   " --launch " + processDirectory() + "no/such/dir/x.launch");
  EXPECT_EQ(run.exit_code, 1) << run.out;
  EXPECT_EQ(bytesOf(output), "old: result\n");
  for (const auto& entry : std::filesystem::directory_iterator(processDirectory())) {
    EXPECT_EQ(entry.path().string().find(".tmp."), std::string::npos) << entry.path() << " left behind";
  }
}

TEST(HardeningTest, DirectoryAsInputIsNamedAsADirectory) {
  const std::string directory = processDirectory() + "a_directory.tum";
  std::filesystem::create_directories(directory);
  const ToolRun run = runCalibrate("--local " + directory + " --global " + globalTum() + " -q");
  EXPECT_EQ(run.exit_code, 2) << run.out;
  EXPECT_NE(run.out.find(directory + ": is a directory"), std::string::npos) << run.out;
}

TEST(HardeningTest, LongFieldIsCutInTheMessage) {
  std::vector<std::string> lines = linesOf(localTum());
  lines[5] = std::string(1 << 20, '7') + "x 0 0 0 0 0 0 1";  // a 1 MB stamp field
  const std::string file = writeLines("long_field.tum", lines);
  const ToolRun run = runCalibrate("--local " + file + " --global " + globalTum() + " -q -o " + processDirectory() + "f.yaml");
  EXPECT_EQ(run.exit_code, 2) << run.out.substr(0, 2000);
  EXPECT_NE(run.out.find(file + ":6:"), std::string::npos) << run.out.substr(0, 2000);
  EXPECT_LT(run.out.size(), 2000u) << "the field is echoed whole";
  EXPECT_NE(run.out.find("(1048577 bytes)"), std::string::npos) << run.out.substr(0, 2000);
}

// As a user's hand-eye CSV: 13 % of the samples out of order and repeated lines. Sorted, counted,
// and calibrated as the clean file.
TEST(HardeningTest, HandEyeCsvWithLateSamplesAndRepeatedLinesIsSortedAndCounted) {
  std::vector<std::string> lines = linesOf(generalMotionDataSet().local_hand_eye);
  std::size_t swapped = 0;
  for (std::size_t k = 20; k + 1 < lines.size(); k += 7, ++swapped) std::swap(lines[k], lines[k + 1]);
  for (std::size_t k : {300u, 1200u}) lines.insert(lines.begin() + static_cast<long>(k), lines[k]);
  const std::string file = writeLines("late_hand_eye.csv", lines);
  const std::string output = processDirectory() + "late_hand_eye.json";
  const ToolRun run = runCalibrate("--local " + file + " --global " + globalTum() + " -q --json -o " + output);
  ASSERT_EQ(run.exit_code, 0) << run.out;
  const nlohmann::json local = readJson(output).at("input").at("local");
  EXPECT_EQ(local.at("reordered").get<std::size_t>(), swapped);
  EXPECT_EQ(local.at("rejected").at("duplicate_stamps").get<int>(), 2);
  EXPECT_EQ(local.at("used").get<std::size_t>(), lines.size() - 2);
}

TEST(HardeningTest, MisspelledConfigKeyIsRefusedNamingTheNearestOption) {
  const std::string config = writeText("typo.yaml", "local: " + localTum() + "\nglobal: " + globalTum() +
                                                        "\ntime-ofset-search: [-1, 1]\n");
  const ToolRun run = runCalibrate("--config " + config + " -q -o " + processDirectory() + "typo.yaml.out");
  EXPECT_EQ(run.exit_code, 2) << run.out;
  EXPECT_NE(run.out.find("line 3: 'time-ofset-search' is not an option; did you mean 'time-offset-search'?"),
            std::string::npos) << run.out;
}

}  // namespace
}  // namespace obscal::test
