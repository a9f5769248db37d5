#include "imu_stream.h"

#include <algorithm>

#include "obscal/core/errors.h"

namespace obscal::detail {

std::size_t ImuStream::indexAt(Timestamp t) const {
  const auto after = std::upper_bound(samples_.begin(), samples_.end(), t,
                                      [](Timestamp value, const StampedImuSample& s) { return value < s.t_ns; });
  return after == samples_.begin() ? 0 : static_cast<std::size_t>(after - samples_.begin()) - 1;
}

bool ImuStream::gapBetween(Timestamp t0, Timestamp t1) const {
  const Timestamp max_gap = fromSeconds(max_gap_s_);
  for (std::size_t k = indexAt(t0); k + 1 < samples_.size() && samples_[k].t_ns <= t1; ++k) {
    if (samples_[k + 1].t_ns - samples_[k].t_ns > max_gap) return true;
  }
  return false;
}

std::shared_ptr<ImuPreintegration> ImuStream::preintegrate(Timestamp t_i, Timestamp t_j,
                                                           const Eigen::Vector3d& b_gyro,
                                                           const Eigen::Vector3d& b_accel,
                                                           const ImuNoiseDensities& noise) const {
  if (!covers(t_i) || !covers(t_j) || t_j < t_i) {
    throw InvalidArgument("ImuStream::preintegrate: [" + std::to_string(t_i) + ", " + std::to_string(t_j) +
                          "] ns is not inside the buffered IMU data");
  }
  auto out = std::make_shared<ImuPreintegration>(b_gyro, b_accel, noise);
  const std::size_t first = indexAt(t_i);
  const bool one_piece = first + 1 >= samples_.size() || samples_[first + 1].t_ns >= t_j;
  if (one_piece) {
    // Inside one sample interval: two halves, each by its own midpoint, so that the increment has
    // the two pieces its covariance needs to be regular (imu_preintegration.h).
    const Timestamp middle = t_i + (t_j - t_i) / 2;
    out->integrate(at(t_i + (middle - t_i) / 2), toSeconds(middle - t_i));
    out->integrate(at(middle + (t_j - middle) / 2), toSeconds(t_j - middle));
    return out;
  }
  Timestamp t = t_i;
  for (std::size_t k = first; t < t_j; ++k) {
    const Timestamp end = k + 1 < samples_.size() ? std::min(samples_[k + 1].t_ns, t_j) : t_j;
    out->integrate(at(t + (end - t) / 2), toSeconds(end - t));
    t = end;
  }
  return out;
}

ImuSample ImuStream::at(Timestamp t) const {
  const std::size_t k = indexAt(t);
  if (k + 1 >= samples_.size() || t <= samples_[k].t_ns) return samples_[k].sample;
  const double s = toSeconds(t - samples_[k].t_ns) / toSeconds(samples_[k + 1].t_ns - samples_[k].t_ns);
  const ImuSample& a = samples_[k].sample;
  const ImuSample& b = samples_[k + 1].sample;
  return {(1.0 - s) * a.gyro + s * b.gyro, (1.0 - s) * a.accel + s * b.accel};
}

Trajectory ImuStream::attitudeTrajectory(const Eigen::Vector3d& b_gyro) const {
  std::vector<StampedPose> poses;
  poses.reserve(samples_.size());
  SO3 C;
  for (std::size_t k = 0; k < samples_.size(); ++k) {
    if (k > 0) {
      const double dt = toSeconds(samples_[k].t_ns - samples_[k - 1].t_ns);
      const Eigen::Vector3d midpoint = 0.5 * (samples_[k - 1].sample.gyro + samples_[k].sample.gyro);
      C = C.compose(SO3::Exp((midpoint - b_gyro) * dt));
    }
    poses.push_back({samples_[k].t_ns, SE3(C, Eigen::Vector3d::Zero())});
  }
  return Trajectory(std::move(poses));
}

std::vector<Timestamp> ImuStream::stamps() const {
  std::vector<Timestamp> out;
  out.reserve(samples_.size());
  for (const StampedImuSample& s : samples_) out.push_back(s.t_ns);
  return out;
}

void ImuStream::trimBefore(Timestamp t) {
  if (samples_.size() <= kMinimumKept) return;
  const std::size_t keep_from = std::min(indexAt(t), samples_.size() - kMinimumKept);
  samples_.erase(samples_.begin(), samples_.begin() + static_cast<std::ptrdiff_t>(keep_from));
}

}  // namespace obscal::detail
