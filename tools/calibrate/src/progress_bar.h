// A progress bar on stderr for obscal_calibrate's stages ("calibrating [####    ]  42%", "detecting
// [#   ]   5%"), redrawn
// only when the percentage changes and erased when it goes out of scope; disabled when stderr is
// not a terminal or --quiet.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdio>

namespace obscal::tools {

class ProgressBar {
 public:
  // `label`: a string literal naming the stage.
  ProgressBar(std::size_t total, bool enabled, const char* label = "calibrating")
      : total_(total), enabled_(enabled && total > 0), label_(label) {}
  ~ProgressBar() {
    if (enabled_) std::fprintf(stderr, "\r%60s\r", "");
  }
  void update(std::size_t done) {
    if (!enabled_) return;
    const int percent = static_cast<int>(100 * std::min(done, total_) / total_);
    if (percent == last_) return;
    last_ = percent;
    const int width = 40;
    const int filled = width * percent / 100;
    std::fprintf(stderr, "\r%s [%.*s%*s] %3d%%", label_, filled, "########################################",
                 width - filled, "", percent);
    std::fflush(stderr);
  }

 private:
  std::size_t total_;
  bool enabled_;
  const char* label_;
  int last_ = -1;
};

}  // namespace obscal::tools
