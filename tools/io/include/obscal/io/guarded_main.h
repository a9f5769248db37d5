// The outermost frame of every obscal tool: no exception ends a tool through std::terminate.
//
// Contract
//   guardedMain(tool, body) returns body()'s exit code. An exception escaping body is printed to
//   stderr as "<tool>: <message>" (as printable text, obscal/io/printable_text.h) and mapped to an
//   exit code: obscal::InvalidArgument (bad input, InputError included) -> 2; std::bad_alloc ->
//   1 ("out of memory"); any other exception -> 1 ("unexpected error"). The tools catch what they
//   expect themselves; this is the net below them.
#pragma once

#include <exception>
#include <iostream>
#include <new>

#include "obscal/core/errors.h"
#include "obscal/io/printable_text.h"

namespace obscal::io {

constexpr int kGuardedExitBadInput = 2;
constexpr int kGuardedExitFailure = 1;

template <typename Body>
int guardedMain(const char* tool, Body&& body) noexcept {
  try {
    try {
      return body();
    } catch (const InvalidArgument& e) {
      std::cerr << tool << ": " << printableText(e.what()) << std::endl;
      return kGuardedExitBadInput;
    } catch (const std::bad_alloc&) {
      std::cerr << tool << ": out of memory" << std::endl;
      return kGuardedExitFailure;
    } catch (const std::exception& e) {
      std::cerr << tool << ": unexpected error: " << printableText(e.what()) << std::endl;
      return kGuardedExitFailure;
    } catch (...) {
      std::cerr << tool << ": unexpected error (unknown exception)" << std::endl;
      return kGuardedExitFailure;
    }
  } catch (...) {  // printing itself failed
    return kGuardedExitFailure;
  }
}

}  // namespace obscal::io
