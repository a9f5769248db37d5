// expectInvalidArgumentNaming(f, text): f() must throw obscal::InvalidArgument whose message contains
// `text` (the value or field it names).
#pragma once

#include <string>

#include <gtest/gtest.h>

#include "obscal/core/errors.h"

namespace obscal::test {

template <typename F>
void expectInvalidArgumentNaming(F&& f, const std::string& text) {
  try {
    f();
    ADD_FAILURE() << "no InvalidArgument naming " << text;
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
  }
}

}  // namespace obscal::test
