#include "obscal/io/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "obscal/core/errors.h"

namespace obscal {
namespace io {
namespace {

// Unique within the machine: process id plus a per-process counter (threads may write concurrently).
std::string temporaryPathFor(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  return path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
}

}  // namespace

void writeFileAtomically(const std::string& path, const std::function<void(const std::string&)>& write) {
  const std::string temporary = temporaryPathFor(path);
  try {
    write(temporary);
    if (std::rename(temporary.c_str(), path.c_str()) != 0) {
      throw Error("cannot rename '" + temporary + "' to '" + path + "': " + std::strerror(errno));
    }
  } catch (...) {
    std::remove(temporary.c_str());
    throw;
  }
}

void writeTextFileAtomically(const std::string& path, const std::string& text) {
  writeFileAtomically(path, [&](const std::string& temporary) {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw Error("cannot open '" + temporary + "' for writing (output '" + path + "')");
    out << text;
    out.close();
    if (!out) throw Error("cannot write '" + temporary + "' (output '" + path + "')");
  });
}

}  // namespace io
}  // namespace obscal
