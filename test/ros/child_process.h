// A child process in its own process group, for tests that drive ROS tools (roscore, rosbag,
// roslaunch, the node): every wait has a timeout, and the destructor ends the whole group, so a
// failing test can neither hang nor leave processes behind.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace obscal::test {

class ChildProcess {
 public:
  // Starts argv[0] (an absolute path) with argv, stdout and stderr appended to log_path.
  ChildProcess(const std::vector<std::string>& argv, const std::string& log_path);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // The exit code (128 + signal when killed by a signal), or nullopt if still running at the timeout.
  std::optional<int> waitFor(std::chrono::milliseconds timeout);
  // SIGINT to the group (ROS tools shut down cleanly on it), then SIGKILL after `grace`; the exit code.
  int stop(std::chrono::milliseconds grace = std::chrono::seconds(10));
  // SIGINT to the group and return at once. Safe from another thread: it touches only the pid,
  // which stays the child's (a zombie until reaped) even after the child exited.
  void interrupt() const;
  bool running();
  const std::string& logPath() const { return log_path_; }
  std::string log() const;

 private:
  pid_t pid_ = -1;
  std::optional<int> exit_code_;
  std::string log_path_;
};

}  // namespace obscal::test
