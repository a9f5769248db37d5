// The error every obscal reader throws for bad input: it names the file (or bag topic) and, where
// there is one, the line at fault. Tools map it to exit code 2.
#pragma once

#include <cstddef>
#include <string>

#include "obscal/core/errors.h"

namespace obscal::io {

class InputError : public InvalidArgument {
 public:
  // "<source>: <message>" or "<source>:<line>: <message>" (line counted from 1; 0 = no line).
  InputError(const std::string& source, std::size_t line, const std::string& message)
      : InvalidArgument(line == 0 ? source + ": " + message : source + ":" + std::to_string(line) + ": " + message),
        source_(source),
        line_(line) {}

  const std::string& source() const { return source_; }
  std::size_t line() const { return line_; }

 private:
  std::string source_;
  std::size_t line_;
};

}  // namespace obscal::io
