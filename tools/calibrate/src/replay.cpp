#include "replay.h"

#include <cstdio>
#include <limits>

namespace obscal::tools {
namespace {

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

}  // namespace

void replay(const LoadedInput& in, Calibrator& calibrator, bool show_progress) {
  const std::size_t n_local = in.local.size();
  const std::size_t n_global = in.position_sensor ? in.global_positions.size() : in.global_poses.size();
  ProgressBar progress(n_local + n_global, show_progress);
  const auto globalStamp = [&](std::size_t j) {
    return in.position_sensor ? in.global_positions[j].t_ns : in.global_poses[j].t_ns;
  };
  std::size_t i = 0, j = 0;
  while (i < n_local || j < n_global) {
    const Timestamp t_global = j < n_global ? globalStamp(j) : std::numeric_limits<Timestamp>::max();
    if (i < n_local && in.local[i].t_ns <= t_global) {
      calibrator.addLocalPose(in.local[i].t_ns, in.local[i].T_ab);
      ++i;
    } else if (in.position_sensor) {
      const auto& cov = in.global_position_covariances[j];
      calibrator.addGlobalPosition(in.global_positions[j].t_ns, in.global_positions[j].r, cov ? &*cov : nullptr);
      ++j;
    } else {
      const auto& cov = in.global_pose_covariances[j];
      calibrator.addGlobalPose(in.global_poses[j].t_ns, in.global_poses[j].T_ab, cov ? &*cov : nullptr);
      ++j;
    }
    progress.update(i + j);
  }
}

}  // namespace obscal::tools
