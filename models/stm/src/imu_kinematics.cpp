#include "obscal/stm/imu_kinematics.h"

#include <cmath>
#include <sstream>

#include "obscal/core/errors.h"
#include "obscal/core/skew.h"

namespace obscal {

void ImuNominalTrajectory::validate() const {
  if (!g_a.allFinite()) throw InvalidArgument("ImuNominalTrajectory: gravity is not finite");
  if (t_ns.size() < 2) throw InvalidArgument("ImuNominalTrajectory: needs at least two stamps");
  if (states.size() != t_ns.size() || samples.size() + 1 != t_ns.size()) {
    std::ostringstream msg;
    msg << "ImuNominalTrajectory: sizes disagree (" << t_ns.size() << " stamps, " << states.size() << " states, "
        << samples.size() << " samples; expected N+1, N+1, N)";
    throw InvalidArgument(msg.str());
  }
  for (std::size_t k = 0; k + 1 < t_ns.size(); ++k) {
    if (t_ns[k + 1] <= t_ns[k]) {
      std::ostringstream msg;
      msg << "ImuNominalTrajectory: stamps do not strictly increase at index " << k + 1;
      throw InvalidArgument(msg.str());
    }
  }
}

Eigen::Matrix3d so3Gamma2(const Eigen::Vector3d& phi) {
  const double t = phi.norm();
  const Eigen::Matrix3d P = skew(phi);
  double c1 = 0.0;
  double c2 = 0.0;
  if (t < 1e-2) {
    // Taylor series: the closed forms cancel catastrophically for small angles.
    const double t2 = t * t;
    c1 = 1.0 / 6.0 - t2 / 120.0 + t2 * t2 / 5040.0;
    c2 = 1.0 / 24.0 - t2 / 720.0 + t2 * t2 / 40320.0;
  } else {
    c1 = (t - std::sin(t)) / (t * t * t);
    c2 = (0.5 * t * t + std::cos(t) - 1.0) / (t * t * t * t);
  }
  return 0.5 * Eigen::Matrix3d::Identity() + c1 * P + c2 * P * P;
}

ImuState propagateImuState(const ImuState& x, const ImuSample& u, double dt_s, const Eigen::Vector3d& g_a) {
  if (!(dt_s >= 0.0) || !std::isfinite(dt_s)) throw InvalidArgument("propagateImuState: dt must be finite and >= 0");
  if (!u.gyro.allFinite() || !u.accel.allFinite()) throw InvalidArgument("propagateImuState: sample is not finite");
  const Eigen::Vector3d omega = u.gyro - x.b_gyro;
  const Eigen::Vector3d a = u.accel - x.b_accel;
  const Eigen::Vector3d phi = omega * dt_s;
  const Eigen::Matrix3d& C = x.C_ab().matrix();
  const double h = dt_s;
  // Exact solution for constant omega, a (header): C(s) = C Exp(omega s) integrated once and twice.
  const Eigen::Vector3d v = x.v_ba_a() + g_a * h + C * (h * (SO3::leftJacobian(phi) * a));
  const Eigen::Vector3d r = x.r_ba_a() + x.v_ba_a() * h + 0.5 * h * h * g_a + C * (h * h * (so3Gamma2(phi) * a));
  ImuState out;
  out.X_ab = SE23(x.C_ab() * SO3::Exp(phi), v, r);
  out.b_gyro = x.b_gyro;
  out.b_accel = x.b_accel;
  return out;
}

ImuNominalTrajectory propagateImu(const ImuState& x0, const std::vector<StampedImuSample>& samples,
                                  const Eigen::Vector3d& g_a) {
  if (samples.size() < 2) throw InvalidArgument("propagateImu: needs at least two samples");
  ImuNominalTrajectory out;
  out.g_a = g_a;
  out.t_ns.reserve(samples.size());
  out.states.reserve(samples.size());
  out.samples.reserve(samples.size() - 1);
  out.t_ns.push_back(samples.front().t_ns);
  out.states.push_back(x0);
  for (std::size_t k = 0; k + 1 < samples.size(); ++k) {
    if (samples[k + 1].t_ns <= samples[k].t_ns) {
      std::ostringstream msg;
      msg << "propagateImu: sample stamps do not strictly increase at index " << k + 1;
      throw InvalidArgument(msg.str());
    }
    const double dt = toSeconds(samples[k + 1].t_ns - samples[k].t_ns);
    out.states.push_back(propagateImuState(out.states.back(), samples[k].sample, dt, g_a));
    out.samples.push_back(samples[k].sample);
    out.t_ns.push_back(samples[k + 1].t_ns);
  }
  return out;
}

}  // namespace obscal
