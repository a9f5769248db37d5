// Helpers of the reader tests: the message of the InputError a reader throws (to check what it
// names), and text with one line replaced (to break one key of a valid file).
#pragma once

#include <functional>
#include <string>

#include "obscal/io/input_error.h"

namespace obscal::io::test {

// The InputError's message, or "(no error)" when `read` returns; any other exception escapes.
inline std::string inputErrorOf(const std::function<void()>& read) {
  try {
    read();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

// `text` with the line holding `key` (its first occurrence) replaced by `replacement`, which
// carries its own indentation; an empty replacement removes the line.
inline std::string withLine(std::string text, const std::string& key, const std::string& replacement) {
  const std::size_t at = text.find(key);
  const std::size_t begin = text.rfind('\n', at) == std::string::npos ? 0 : text.rfind('\n', at) + 1;
  const std::size_t end = text.find('\n', at) + 1;
  return text.replace(begin, end - begin, replacement.empty() ? "" : replacement + "\n");
}

}  // namespace obscal::io::test
