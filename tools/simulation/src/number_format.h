// Shortest decimal text that reads back as the same double (std::to_chars), so files are exact,
// deterministic and readable (0.015 rather than 0.014999999999999999).
#pragma once

#include <charconv>
#include <string>

namespace obscal {
namespace simulation {
namespace detail {

inline std::string formatDouble(double value) {
  char buffer[32];
  const std::to_chars_result result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

}  // namespace detail
}  // namespace simulation
}  // namespace obscal
