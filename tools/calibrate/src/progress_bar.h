// A progress bar on stderr for obscal_calibrate's replay ("calibrating [####    ]  42%"), redrawn
// only when the percentage changes and erased when it goes out of scope; disabled when stderr is
// not a terminal or --quiet.
#pragma once

#include <cstddef>
#include <cstdio>

namespace obscal::tools {

class ProgressBar {
 public:
  ProgressBar(std::size_t total, bool enabled) : total_(total), enabled_(enabled && total > 0) {}
  ~ProgressBar() {
    if (enabled_) std::fprintf(stderr, "\r%60s\r", "");
  }
  void update(std::size_t done) {
    if (!enabled_) return;
    const int percent = static_cast<int>(100 * done / total_);
    if (percent == last_) return;
    last_ = percent;
    const int width = 40;
    const int filled = width * percent / 100;
    std::fprintf(stderr, "\rcalibrating [%.*s%*s] %3d%%", filled, "########################################",
                 width - filled, "", percent);
    std::fflush(stderr);
  }

 private:
  std::size_t total_;
  bool enabled_;
  int last_ = -1;
};

}  // namespace obscal::tools
