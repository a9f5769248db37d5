// A YAML config file with the long option names means the same as the command line, and one input
// always gives the same result file, byte for byte.
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "process_directory.h"
#include "simulated_data_set.h"
#include "tool_run.h"

namespace obscal::test {
namespace {

std::string resultOf(const std::string& arguments, const std::string& name) {
  const std::string output = processDirectory() + name;
  const ToolRun run = runCalibrate(arguments + " -q -o " + output);
  EXPECT_EQ(run.exit_code, 0) << run.out;
  return readText(output);
}

TEST(ConfigAndDeterminismTest, ConfigFileGivesTheSameResultAsTheCommandLine) {
  const SimulatedDataSet& d = generalMotionDataSet();
  // Non-default values of every kind of option (flag, number, list, text), so that a config file
  // the tool ignored would show.
  const std::string config = processDirectory() + "options.yaml";
  std::ofstream(config) << "local: " << d.local_tum << "\nglobal: " << d.global_tum
                        << "\njson: true\nwindow: 40\ntime-offset-search: [-1.5, 2.5]\nlocal-rotation-noise: 0.003\n"
                           "global-translation-noise: 0.002\nbody-frame: base_link\n";
  const std::string from_file = resultOf("--config " + config, "from_config.json");
  const std::string from_command_line = resultOf("--local " + d.local_tum + " --global " + d.global_tum +
                                                     " --json --window 40 --time-offset-search -1.5 2.5"
                                                     " --local-rotation-noise 0.003 --global-translation-noise 0.002"
                                                     " --body-frame base_link",
                                                 "from_command_line.json");
  EXPECT_EQ(from_file, from_command_line);
  const std::string defaults = resultOf("--local " + d.local_tum + " --global " + d.global_tum + " --json", "defaults.json");
  EXPECT_NE(from_file, defaults) << "the options of this test must change the result, or it proves nothing";
}

TEST(ConfigAndDeterminismTest, SameInputGivesByteIdenticalResults) {
  const SimulatedDataSet& d = generalMotionDataSet();
  for (const std::string& format : {std::string("--json"), std::string("")}) {
    const std::string arguments = "--bag " + d.bag + " --local-topic /odom --global-topic /gps/fix " + format;
    const std::string first = resultOf(arguments, "first");
    EXPECT_FALSE(first.empty());
    EXPECT_EQ(first, resultOf(arguments, "second")) << format;
  }
}

}  // namespace
}  // namespace obscal::test
