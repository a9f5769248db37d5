// A path in the test's temporary directory that belongs to this process alone. ctest runs every
// test case as a process of its own and several at once (-j2), so a fixed name or a per-process
// counter would let two tests write, read and remove one another's files.
#pragma once

#include <unistd.h>

#include <string>

#include <gtest/gtest.h>

namespace obscal::test {

inline std::string uniqueTempPath(const std::string& name) {
  return ::testing::TempDir() + "obscal_" + std::to_string(::getpid()) + "_" + name;
}

}  // namespace obscal::test
