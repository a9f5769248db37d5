// Headless Chromium for the report tests: find it, and run it on a file with its own temporary
// profile, under timeout(1), capturing the DOM (stdout) and the log (stderr) separately.
//
// Contract
//   chromiumPath() is the executable on PATH ("chromium", Debian's package), or empty.
//   runChromium(args, dir) runs `timeout -k 2 <kChromiumTimeoutS> chromium --headless --no-sandbox
//   --disable-gpu --user-data-dir=<dir>/profile-<n> --enable-logging=stderr --v=0 <args>` and returns
//   the exit code with stdout and stderr; a run that timed out exits 124 (or 137 when killed).
//   consoleMessages(log) lists the page's console lines (Chromium logs them as "...:CONSOLE(...)"
//   or ":CONSOLE:" at --v=0): console.log/error calls, Content-Security-Policy violations, failed
//   loads. An empty list means the page logged nothing.
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace obscal::test {

constexpr int kChromiumTimeoutS = 20;

inline std::string chromiumPath() {
  FILE* pipe = popen("command -v chromium 2>/dev/null", "r");
  char buffer[512] = {0};
  std::string out;
  if (pipe) {
    while (std::fgets(buffer, sizeof(buffer), pipe)) out += buffer;
    pclose(pipe);
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

struct ChromiumRun {
  int exit_code = -1;
  std::string out;  // stdout (the DOM with --dump-dom)
  std::string log;  // stderr
};

inline std::string readWhole(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline ChromiumRun runChromium(const std::string& args, const std::string& dir) {
  static int n = 0;
  const std::string tag = dir + "chromium-" + std::to_string(++n);
  const std::string command = "timeout -k 2 " + std::to_string(kChromiumTimeoutS) + " '" + chromiumPath() +
                              "' --headless --no-sandbox --disable-gpu --user-data-dir='" + tag +
                              "-profile' --enable-logging=stderr --v=0 " + args + " > '" + tag + ".out' 2> '" + tag +
                              ".log' < /dev/null";
  const int status = std::system(command.c_str());
  ChromiumRun run;
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.out = readWhole(tag + ".out");
  run.log = readWhole(tag + ".log");
  return run;
}

inline std::vector<std::string> consoleMessages(const std::string& log) {
  std::vector<std::string> out;
  std::istringstream lines(log);
  for (std::string line; std::getline(lines, line);) {
    if (line.find(":CONSOLE") != std::string::npos) out.push_back(line);
  }
  return out;
}

}  // namespace obscal::test
