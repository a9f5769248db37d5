// Tests on data recorded by others: ../shared/data beside the project (never copied into it).
//
// A clone without that directory still passes: a test whose file is missing skips, naming the
// file. In CI (environment CI=true), where the data is provided, a missing file fails the test
// instead, so that a skip cannot hide a failure.
//
// sharedDataDir(): $OBSCAL_SHARED_DATA_DIR if set (to run the suite as a clone without the data
// would, point it at a directory that does not exist), else the directory CMake configured.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace obscal::test {

inline std::string sharedDataDir() {
  const char* override_dir = std::getenv("OBSCAL_SHARED_DATA_DIR");
  return override_dir != nullptr && override_dir[0] != '\0' ? override_dir : OBSCAL_SHARED_DATA_DIR;
}

inline bool runningInCi() {
  const char* ci = std::getenv("CI");
  return ci != nullptr && std::string(ci) == "true";
}

}  // namespace obscal::test

// Skips the test (fails it in CI) when the shared data file `path` does not exist.
#define OBSCAL_REQUIRE_SHARED_FILE(path)                                                                   \
  do {                                                                                                     \
    const std::string obscal_required_path_ = (path);                                                      \
    if (!std::filesystem::exists(obscal_required_path_)) {                                                 \
      if (::obscal::test::runningInCi()) {                                                                 \
        FAIL() << "CI=true but the shared data file " << obscal_required_path_ << " is missing";           \
      }                                                                                                    \
      GTEST_SKIP() << "needs the shared data file " << obscal_required_path_                              \
                   << " (../shared/data beside the project; see its SOURCES.md), which is missing";        \
    }                                                                                                      \
  } while (false)
