// A directory of its own for each test process under ::testing::TempDir(), removed when the
// process's tests end: ctest runs the tests of one executable as parallel processes, which must not
// overwrite each other's files.
#pragma once

#include <string>

namespace obscal::test {

// The directory path, with a trailing '/'; created on first use.
const std::string& processDirectory();

}  // namespace obscal::test
