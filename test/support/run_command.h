// Running a built tool as a user would, from a test: a shell command, its exit code and its
// combined output.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace obscal::test {

struct ToolRun {
  int exit_code = -1;  // -1 if the command could not run or did not exit normally
  std::string out;     // stdout and stderr together, as a user sees them
};

inline ToolRun runCommand(const std::string& executable, const std::string& arguments) {
  const std::string command = executable + " " + arguments + " 2>&1";
  ToolRun run;
  FILE* pipe = popen(command.c_str(), "r");
  char buffer[4096];
  while (pipe != nullptr && std::fgets(buffer, sizeof(buffer), pipe) != nullptr) run.out += buffer;
  const int status = pipe != nullptr ? pclose(pipe) : -1;
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

}  // namespace obscal::test
