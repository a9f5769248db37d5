// Running obscal_calibrate as a user would: a shell command, its exit code and its combined output.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace obscal::test {

struct ToolRun {
  int exit_code = -1;
  std::string out;  // stdout and stderr together, as a user sees them
};

inline ToolRun runCalibrate(const std::string& arguments) {
  const std::string command = std::string(OBSCAL_CALIBRATE_EXE) + " " + arguments + " 2>&1";
  ToolRun run;
  FILE* pipe = popen(command.c_str(), "r");
  char buffer[4096];
  while (pipe != nullptr && std::fgets(buffer, sizeof(buffer), pipe) != nullptr) run.out += buffer;
  const int status = pipe != nullptr ? pclose(pipe) : -1;
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

inline std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

inline bool exists(const std::string& path) { return std::filesystem::exists(path); }

}  // namespace obscal::test
