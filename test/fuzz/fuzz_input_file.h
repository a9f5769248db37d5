// Shared by the fuzz targets whose parser reads a file: the input bytes are written to a file of
// this process's own (in /dev/shm when it exists, so that no disk is touched), and its path given.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace obscal::fuzz {

inline std::string writeInputFile(const std::uint8_t* data, std::size_t size, const char* suffix) {
  static const std::string directory = access("/dev/shm", W_OK) == 0 ? "/dev/shm/" : "/tmp/";
  const std::string path = directory + "obscal_fuzz_" + std::to_string(getpid()) + suffix;
  FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) std::abort();
  if (size > 0 && std::fwrite(data, 1, size, f) != size) std::abort();
  std::fclose(f);
  return path;
}

}  // namespace obscal::fuzz
