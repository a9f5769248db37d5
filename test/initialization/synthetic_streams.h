// Synthetic local and global streams with a known truth for the initialization tests.
//
// The body moves along an analytic T_ob(s) (s = body time in seconds since kEpochNs). The global
// stream is T_ac = T_ao T_ob(t_c + tau) T_bc sampled at its own rate on its own stamps t_c, with
// left-perturbation noise: C = Exp(n_phi) C_true, r = r_true + n_r. Stamps are integer nanoseconds.
#pragma once

#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "obscal/core/trajectory.h"

namespace obscal::test {

constexpr Timestamp kEpochNs = 1'700'000'000LL * kNanosecondsPerSecond;

enum class MotionKind {
  kGeneral,       // rotation about changing axes, varying speed, non-periodic (slow chirps)
  kPlanar,        // yaw about o's z axis only, motion in the xy plane
  kConstantRate,  // constant yaw rate, circle at constant speed
  kNoRotation,    // fixed orientation, translating
  kPeriodic,      // rotation and translation repeating with period 2 pi s
  kStraightLine,  // general rotation, position on a line
};

inline SE3 motionPose(MotionKind kind, double s) {
  using std::sin;
  using std::cos;
  switch (kind) {
    case MotionKind::kGeneral: {
      const Eigen::Vector3d phi(0.6 * sin(0.9 * s + 0.003 * s * s) + 0.3 * sin(2.3 * s + 1.0),
                                0.5 * sin(1.3 * s + 0.5) + 0.2 * sin(3.1 * s - 0.002 * s * s),
                                0.8 * sin(0.7 * s + 2.0) + 0.3 * sin(1.7 * s + 0.001 * s * s));
      const Eigen::Vector3d r(3.0 * sin(0.31 * s) + 0.5 * sin(1.1 * s + 0.002 * s * s),
                              2.0 * sin(0.43 * s + 1.0) + 0.4 * sin(1.7 * s),
                              0.5 * sin(0.6 * s) + 0.2 * sin(2.1 * s + 0.001 * s * s));
      return SE3(SO3::Exp(phi), r);
    }
    case MotionKind::kPlanar: {
      const double yaw = 0.9 * sin(0.9 * s + 0.003 * s * s) + 0.4 * sin(2.1 * s + 1.0);
      const Eigen::Vector3d r(3.0 * sin(0.31 * s) + 0.5 * sin(1.1 * s + 0.002 * s * s),
                              2.0 * sin(0.43 * s + 1.0) + 0.4 * sin(1.7 * s), 0.0);
      return SE3(SO3::Exp(Eigen::Vector3d(0.0, 0.0, yaw)), r);
    }
    case MotionKind::kConstantRate:
      return SE3(SO3::Exp(Eigen::Vector3d(0.0, 0.0, 0.7 * s)), Eigen::Vector3d(2.0 * cos(0.7 * s), 2.0 * sin(0.7 * s), 0.0));
    case MotionKind::kNoRotation:
      return SE3(SO3::Identity(), Eigen::Vector3d(3.0 * sin(0.31 * s), 2.0 * sin(0.43 * s + 1.0), 0.0));
    case MotionKind::kPeriodic:
      return SE3(SO3::Exp(Eigen::Vector3d(0.8 * sin(s), 0.4 * sin(2.0 * s + 1.0), 0.3 * sin(3.0 * s))),
                 Eigen::Vector3d(2.0 * sin(s), 1.0 * sin(2.0 * s), 0.0));
    case MotionKind::kStraightLine: {
      const SE3 general = motionPose(MotionKind::kGeneral, s);
      return SE3(general.rotation(), Eigen::Vector3d(1.0, 0.5, 0.2) * (3.0 * sin(0.31 * s) + 0.5 * sin(1.1 * s)));
    }
  }
  return SE3();
}

// Samples at stamps first_s + k / rate_hz (seconds since kEpochNs on the stream's clock) for
// duration_s, each mapped to body time stamp + tau_s.
struct StreamSpec {
  double first_s = 0.0;
  double duration_s = 0.0;
  double rate_hz = 100.0;
  double rotation_noise_rad = 0.0;
  double position_noise_m = 0.0;
};

struct Truth {
  MotionKind kind = MotionKind::kGeneral;
  double tau_bc_s = 0.0;
  SE3 T_ao = SE3(SO3::Exp(Eigen::Vector3d(0.1, -0.2, 1.3)), Eigen::Vector3d(10.0, -4.0, 1.5));
  SE3 T_bc = SE3(SO3::Exp(Eigen::Vector3d(0.3, -1.2, 2.0)), Eigen::Vector3d(0.12, -0.25, 0.4));
};

class StreamMaker {
 public:
  explicit StreamMaker(unsigned seed) : rng_(seed) {}

  // The body's own stream T_ob on the body clock.
  Trajectory local(const Truth& truth, const StreamSpec& spec) {
    return Trajectory(sample(spec, 0.0, [&](double s) { return motionPose(truth.kind, s); }));
  }
  // The global pose sensor T_ac on its clock: T_ao T_ob(t_c + tau) T_bc.
  Trajectory globalPoses(const Truth& truth, const StreamSpec& spec) {
    return Trajectory(
        sample(spec, truth.tau_bc_s, [&](double s) { return truth.T_ao * motionPose(truth.kind, s) * truth.T_bc; }));
  }
  // A global position sensor (GPS antenna at r_cb_b): r_ca_a(t_c) = T_ao T_ob(t_c + tau) r_cb_b.
  std::vector<StampedPosition> globalPositions(const Truth& truth, const StreamSpec& spec) {
    std::vector<StampedPosition> out;
    for (const StampedPose& p : sample(spec, truth.tau_bc_s, [&](double s) {
           return SE3(SO3(), (truth.T_ao * motionPose(truth.kind, s)).act(truth.T_bc.translation()));
         })) {
      out.push_back({p.t_ns, p.T_ab.translation()});
    }
    return out;
  }

 private:
  template <typename PoseOf>
  std::vector<StampedPose> sample(const StreamSpec& spec, double tau_s, PoseOf pose_of) {
    std::normal_distribution<double> unit(0.0, 1.0);
    auto noise = [&](double sigma) -> Eigen::Vector3d {
      return Eigen::Vector3d(unit(rng_), unit(rng_), unit(rng_)) * sigma;
    };
    std::vector<StampedPose> out;
    const auto count = static_cast<long long>(std::floor(spec.duration_s * spec.rate_hz));
    for (long long k = 0; k <= count; ++k) {
      const Timestamp t_ns = kEpochNs + fromSeconds(spec.first_s + static_cast<double>(k) / spec.rate_hz);
      const SE3 truth = pose_of(toSeconds(t_ns - kEpochNs) + tau_s);
      out.push_back({t_ns, SE3(truth.rotation().plus(noise(spec.rotation_noise_rad)),
                               truth.translation() + noise(spec.position_noise_m))});
    }
    return out;
  }

  std::mt19937 rng_;
};

// Angle of C_est C_true^T.
inline double angleBetween(const SO3& C_est, const SO3& C_true) { return (C_est * C_true.inverse()).Log().norm(); }

}  // namespace obscal::test
