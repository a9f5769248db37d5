#include "process_directory.h"

#include <unistd.h>

#include <filesystem>

#include <gtest/gtest.h>

namespace obscal::test {
namespace {

std::filesystem::path directoryPath() {
  return std::filesystem::path(::testing::TempDir()) / ("obscal_calibrate_cli_" + std::to_string(::getpid()));
}

class RemoveProcessDirectory : public ::testing::Environment {
 public:
  void TearDown() override { std::filesystem::remove_all(directoryPath()); }
};

// Registered before main: gtest_main runs every registered environment's TearDown at the end.
[[maybe_unused]] ::testing::Environment* const kCleanup =
    ::testing::AddGlobalTestEnvironment(new RemoveProcessDirectory);

}  // namespace

const std::string& processDirectory() {
  static const std::string directory = [] {
    std::filesystem::create_directories(directoryPath());
    return directoryPath().string() + "/";
  }();
  return directory;
}

}  // namespace obscal::test
