#include "obscal/simulation/stream_drift.h"

#include <cmath>
#include <string>

#include "obscal/core/errors.h"
#include "random.h"

namespace obscal {
namespace simulation {
namespace {

constexpr std::uint32_t kWorldAlignmentDriftTag = 6;  // sensor_streams.cpp uses 1-5

void requireRate(double rate, const std::string& field) {
  if (!std::isfinite(rate) || rate < 0.0) {
    throw InvalidArgument(field + " must be finite and >= 0, got " + std::to_string(rate));
  }
}

template <class Sample, class StampOf>
void requireIncreasing(const std::vector<Sample>& samples, StampOf stampOf, const std::string& what) {
  for (std::size_t k = 1; k < samples.size(); ++k) {
    if (stampOf(samples[k]) <= stampOf(samples[k - 1])) {
      throw InvalidArgument(what + ": stamps must increase strictly (sample " + std::to_string(k) + ")");
    }
  }
}

Eigen::Vector3d gaussian(std::mt19937& rng, double sigma) {
  return Eigen::Vector3d(sigma * detail::standardNormal(rng), sigma * detail::standardNormal(rng),
                         sigma * detail::standardNormal(rng));
}

}  // namespace

std::vector<GlobalPoseSample> applyWorldAlignmentDrift(const std::vector<GlobalPoseSample>& samples,
                                                       const WorldAlignmentDrift& drift,
                                                       std::vector<SE3>* alignments) {
  requireRate(drift.rotation_rad_per_sqrt_s, "WorldAlignmentDrift.rotation_rad_per_sqrt_s");
  requireRate(drift.position_m_per_sqrt_s, "WorldAlignmentDrift.position_m_per_sqrt_s");
  requireIncreasing(samples, [](const GlobalPoseSample& s) { return s.t_c_ns; }, "world-alignment drift");
  if (alignments) alignments->clear();
  const bool drifting = drift.rotation_rad_per_sqrt_s > 0.0 || drift.position_m_per_sqrt_s > 0.0;
  std::mt19937 rng = detail::makeGenerator(drift.seed, kWorldAlignmentDriftTag);
  std::vector<GlobalPoseSample> out;
  out.reserve(samples.size());
  SO3 R;  // W_k = (R, p), identity at the first sample
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < samples.size(); ++k) {
    if (drifting && k > 0) {
      const double sqrt_dt = std::sqrt(toSeconds(samples[k].t_c_ns - samples[k - 1].t_c_ns));
      R = SO3::Exp(gaussian(rng, drift.rotation_rad_per_sqrt_s * sqrt_dt)) * R;
      p += gaussian(rng, drift.position_m_per_sqrt_s * sqrt_dt);
    }
    const SE3 W(R, p);
    if (alignments) alignments->push_back(W);
    out.push_back({samples[k].t_c_ns, drifting ? W * samples[k].T_ac : samples[k].T_ac});
  }
  return out;
}

std::vector<StampedPose> applyOdometryScaleDrift(const std::vector<StampedPose>& poses, double scale_rate_per_s) {
  if (!std::isfinite(scale_rate_per_s)) throw InvalidArgument("odometry scale drift rate must be finite");
  requireIncreasing(poses, [](const StampedPose& s) { return s.t_ns; }, "odometry scale drift");
  if (scale_rate_per_s == 0.0 || poses.empty()) return poses;
  std::vector<StampedPose> out;
  out.reserve(poses.size());
  out.push_back(poses.front());
  Eigen::Vector3d r = poses.front().T_ab.translation();
  for (std::size_t i = 1; i < poses.size(); ++i) {
    const double scale = 1.0 + scale_rate_per_s * toSeconds(poses[i - 1].t_ns - poses.front().t_ns);
    r += scale * (poses[i].T_ab.translation() - poses[i - 1].T_ab.translation());
    out.push_back({poses[i].t_ns, SE3(poses[i].T_ab.rotation(), r)});
  }
  return out;
}

}  // namespace simulation
}  // namespace obscal
