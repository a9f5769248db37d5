// Running obscal_calibrate as a user would: a shell command, its exit code and its combined output.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "run_command.h"

namespace obscal::test {

inline ToolRun runCalibrate(const std::string& arguments) { return runCommand(OBSCAL_CALIBRATE_EXE, arguments); }

inline std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

inline bool exists(const std::string& path) { return std::filesystem::exists(path); }

}  // namespace obscal::test
