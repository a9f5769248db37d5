// Resident memory of this process from /proc/self (Linux), in kB.
#pragma once

#include <malloc.h>

#include <cstddef>
#include <fstream>
#include <string>

namespace obscal::bench {

// A field of /proc/self/status such as "VmRSS" or "VmHWM" (peak RSS); -1 if unavailable.
inline long statusKb(const std::string& field) {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.compare(0, field.size() + 1, field + ":") == 0) return std::stol(line.substr(field.size() + 1));
  }
  return -1;
}

// Resets VmHWM to the current RSS (Linux >= 4.0), so that a later VmHWM is the peak of what follows
// rather than of the earlier benchmark sections. Returns false if the kernel refused.
inline bool resetPeakRss() {
  std::ofstream clear("/proc/self/clear_refs");
  clear << "5";
  return static_cast<bool>(clear.flush());
}

// Bytes of heap in use (glibc mallinfo2: allocated chunks plus mmap'd blocks). Unlike RSS it drops
// when memory is freed, so it shows what the calibrator itself holds even where the allocator
// reuses pages that earlier sections freed (which leave RSS, and its peak, unchanged).
inline std::size_t heapInUseBytes() {
  const struct mallinfo2 info = mallinfo2();
  return info.uordblks + info.hblkhd;
}

}  // namespace obscal::bench
