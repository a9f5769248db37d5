#include "replay.h"

#include <cstdio>
#include "obscal/calib/measurement_log.h"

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
  MeasurementLog log;
  log.position_sensor = in.position_sensor;
  log.local = in.local;
  if (in.position_sensor) {
    for (std::size_t j = 0; j < in.global_positions.size(); ++j) {
      const auto& cov = in.global_position_covariances[j];
      log.global.push_back({in.global_positions[j].t_ns, SE3(), in.global_positions[j].r,
                            cov ? Eigen::MatrixXd(*cov) : Eigen::MatrixXd()});
    }
  } else {
    for (std::size_t j = 0; j < in.global_poses.size(); ++j) {
      const auto& cov = in.global_pose_covariances[j];
      log.global.push_back({in.global_poses[j].t_ns, in.global_poses[j].T_ab, Eigen::Vector3d::Zero(),
                            cov ? Eigen::MatrixXd(*cov) : Eigen::MatrixXd()});
    }
  }
  ProgressBar progress(log.local.size() + log.global.size(), show_progress);
  obscal::replay(log, calibrator, [&](std::size_t done, std::size_t) { progress.update(done); });
}

}  // namespace obscal::tools
