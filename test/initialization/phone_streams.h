// Two phone odometry streams of one rigid body, as phone logs have them: about 33 Hz with
// irregular spacing, occasional gaps, duplicated stamps, clocks far apart.
//
// The body moves along a random smooth hand-held motion T_ob(s) (sums of sinusoids with random
// frequencies, amplitudes and phases about every axis; s = body time in seconds since kEpochNs).
// The local stream samples T_ob on the body clock; the global stream samples
// T_ac = T_ao T_ob(t_c + tau) T_bc on its own clock. Noise is a left perturbation on the rotation
// and additive on the position.
//
// Duplicated stamps: after a sample, with probability duplicate_fraction, a second line carries the
// same stamp and the pose of an instant half a period later (the stamp was not updated). Trajectory
// needs strictly increasing stamps; keepFirstOfEachStamp() keeps the first sample of each stamp, as
// obscal's file readers do, which here is the correctly stamped one.
//
// The motion is drawn from the seed alone, the stamps and noise from seeds derived from it, so a
// regular-stamp and an irregular-stamp version of a case share the same motion.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "obscal/core/trajectory.h"
#include "synthetic_streams.h"

namespace obscal::test {

struct PhoneCase {
  double tau_bc_s = 107.74;
  // Local stream on the body clock [local_first_s, + local_duration_s]; the global stream covers
  // body times [global_first_body_s, + global_duration_s]. Defaults: both 140 s long, so the
  // 66 s they share are less than half of either span.
  double local_first_s = 0.0, local_duration_s = 140.0;
  double global_first_body_s = 74.0, global_duration_s = 140.0;
  double rate_hz = 33.0;
  bool irregular = true;           // periods uniform in [0.6, 1.4] / rate_hz, plus gaps
  double gap_probability = 0.003;  // per step: a gap of 0.3 to 1.0 s
  double duplicate_fraction = 0.13;
  double rotation_noise_rad = 5e-3;
  double position_noise_m = 2e-3;
  Timestamp epoch_ns = kEpochNs;  // stamps are epoch + seconds on each clock
  SE3 T_ao = SE3(SO3::Exp(Eigen::Vector3d(0.1, -0.2, 1.3)), Eigen::Vector3d(10.0, -4.0, 1.5));
  SE3 T_bc = SE3(SO3::Exp(Eigen::Vector3d(0.3, -1.2, 2.0)), Eigen::Vector3d(0.12, -0.25, 0.4));
};

// File order: stamps non-decreasing, duplicates included.
struct PhoneStreams {
  std::vector<StampedPose> local;
  std::vector<StampedPose> global;
};

class HandHeldMotion {
 public:
  explicit HandHeldMotion(unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    for (auto* terms : {&rotation_, &position_}) {
      const bool rotation = terms == &rotation_;
      for (auto& axis : *terms) {
        for (Term& t : axis) {
          t.amplitude = rotation ? 0.05 + 0.3 * uniform(rng) : 0.1 + 0.9 * uniform(rng);
          t.frequency = rotation ? 0.3 + 5.7 * uniform(rng) : 0.05 + 0.55 * uniform(rng);
          t.phase = 2.0 * M_PI * uniform(rng);
        }
      }
    }
  }
  SE3 at(double s) const { return SE3(SO3::Exp(sum(rotation_, s)), sum(position_, s)); }

 private:
  struct Term {
    double amplitude, frequency, phase;
  };
  using Terms = std::array<std::array<Term, 6>, 3>;
  static Eigen::Vector3d sum(const Terms& terms, double s) {
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    for (int axis = 0; axis < 3; ++axis) {
      for (const Term& t : terms[static_cast<std::size_t>(axis)]) v[axis] += t.amplitude * std::sin(t.frequency * s + t.phase);
    }
    return v;
  }
  Terms rotation_{}, position_{};
};

inline PhoneStreams makePhoneStreams(const PhoneCase& c, unsigned seed) {
  const HandHeldMotion motion(seed);
  std::mt19937 rng(seed * 7919u + 1u);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::normal_distribution<double> unit(0.0, 1.0);
  auto noise = [&](double sigma) -> Eigen::Vector3d { return Eigen::Vector3d(unit(rng), unit(rng), unit(rng)) * sigma; };
  const double period = 1.0 / c.rate_hz;

  // Stamps on a stream's own clock, in seconds since the epoch.
  auto stamps = [&](double first_s, double duration_s) {
    std::vector<double> t;
    for (double s = first_s; s <= first_s + duration_s;) {
      t.push_back(s);
      if (!c.irregular) {
        s = first_s + static_cast<double>(t.size()) * period;
      } else if (uniform(rng) < c.gap_probability) {
        s += 0.3 + 0.7 * uniform(rng);
      } else {
        s += period * (0.6 + 0.8 * uniform(rng));
      }
    }
    return t;
  };
  // clock_to_body_s: body time of a stamp on this clock.
  auto sampleStream = [&](const std::vector<double>& t, double clock_to_body_s, auto pose_at_body_time) {
    std::vector<StampedPose> out;
    for (std::size_t k = 0; k < t.size(); ++k) {
      const Timestamp t_ns = c.epoch_ns + fromSeconds(t[k]);
      const int copies = uniform(rng) < c.duplicate_fraction ? 2 : 1;
      for (int copy = 0; copy < copies; ++copy) {
        const double next = k + 1 < t.size() ? t[k + 1] : t[k] + period;
        const double true_s = copy == 0 ? t[k] : 0.5 * (t[k] + next);
        const SE3 truth = pose_at_body_time(true_s + clock_to_body_s);
        out.push_back({t_ns, SE3(truth.rotation().plus(noise(c.rotation_noise_rad)),
                                 truth.translation() + noise(c.position_noise_m))});
      }
    }
    return out;
  };
  PhoneStreams streams;
  streams.local = sampleStream(stamps(c.local_first_s, c.local_duration_s), 0.0, [&](double s) { return motion.at(s); });
  streams.global = sampleStream(stamps(c.global_first_body_s - c.tau_bc_s, c.global_duration_s), c.tau_bc_s,
                                [&](double s) { return c.T_ao * motion.at(s) * c.T_bc; });
  return streams;
}

// The first sample of each stamp (stamps non-decreasing), as obscal's readers keep them.
inline std::vector<StampedPose> keepFirstOfEachStamp(std::vector<StampedPose> poses) {
  poses.erase(std::unique(poses.begin(), poses.end(),
                          [](const StampedPose& a, const StampedPose& b) { return a.t_ns == b.t_ns; }),
              poses.end());
  return poses;
}

}  // namespace obscal::test
