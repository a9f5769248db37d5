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

void writeText(const std::string& temporary, const std::string& path, const std::string& text) {
  std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
  if (!out) throw Error("cannot open '" + temporary + "' for writing (output '" + path + "')");
  out << text;
  out.close();
  if (!out) throw Error("cannot write '" + temporary + "' (output '" + path + "')");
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
  writeFileAtomically(path, [&](const std::string& temporary) { writeText(temporary, path, text); });
}

void writeTextFilesAtomically(const std::vector<std::pair<std::string, std::string>>& path_and_text) {
  std::vector<std::string> temporaries;
  try {
    for (const auto& [path, text] : path_and_text) {
      temporaries.push_back(temporaryPathFor(path));
      writeText(temporaries.back(), path, text);
    }
    for (std::size_t k = 0; k < path_and_text.size(); ++k) {
      const std::string& path = path_and_text[k].first;
      if (std::rename(temporaries[k].c_str(), path.c_str()) != 0) {
        throw Error("cannot rename '" + temporaries[k] + "' to '" + path + "': " + std::strerror(errno));
      }
    }
  } catch (...) {
    for (const std::string& temporary : temporaries) std::remove(temporary.c_str());
    throw;
  }
}

}  // namespace io
}  // namespace obscal
