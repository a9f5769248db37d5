#include "obscal/stm/imu_state_transition.h"

#include "gauss_legendre.h"
#include "obscal/core/errors.h"
#include "obscal/core/skew.h"
#include "obscal/stm/imu_error_dynamics.h"

namespace obscal {
namespace {

// The integrals of the closed form, docs/derivations.md (D18), all from t_0 (names as in the header).
struct ClosedFormBlocks {
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d B = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d Q = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d P = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d R = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
  double T = 0.0;
};

// Extends the integrals over one interval [t, t + h] with constant input. A repeated integral over
// [t_0, t + h] splits into the old value, lower-order old values times powers of h, and a single
// integral over the interval with the Cauchy weight (h - s)^(n-1)/(n-1)!.
void accumulateInterval(ClosedFormBlocks& b, const ImuState& x, const ImuSample& u, double h,
                        const Eigen::Vector3d& g_a) {
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero(), a1 = a, a2 = a, p = a, p1 = a, s = a;
  for (const detail::QuadratureNode& node : detail::gaussLegendre4(h)) {
    const ImuState xs = propagateImuState(x, u, node.s, g_a);
    const Eigen::Matrix3d& C = xs.C_ab().matrix();
    const Eigen::Matrix3d vC = skew(xs.v_ba_a()) * C;
    const double w1 = node.weight * (h - node.s);
    a += node.weight * C;
    a1 += w1 * C;
    a2 += 0.5 * w1 * (h - node.s) * C;
    p += node.weight * vC;
    p1 += w1 * vC;
    s += node.weight * skew(xs.r_ba_a()) * C;
  }
  b.Q += h * b.B + 0.5 * h * h * b.A + a2;
  b.B += h * b.A + a1;
  b.A += a;
  b.R += h * b.P + p1;
  b.P += p;
  b.S += s;
  b.T += h;
}

// Phi from the integrals, docs/derivations.md (D18) (the sign of S differs from the source there).
ImuErrorMatrix transitionFromBlocks(const ClosedFormBlocks& b, const Eigen::Vector3d& g_a) {
  using I = ImuIndex;
  const Eigen::Matrix3d G = skew(g_a);
  ImuErrorMatrix Phi = ImuErrorMatrix::Identity();
  Phi.block<3, 3>(I::kPhi, I::kBiasGyro) = -b.A;
  Phi.block<3, 3>(I::kVelocity, I::kPhi) = b.T * G;
  Phi.block<3, 3>(I::kVelocity, I::kBiasGyro) = -G * b.B - b.P;
  Phi.block<3, 3>(I::kVelocity, I::kBiasAccel) = -b.A;
  Phi.block<3, 3>(I::kPosition, I::kPhi) = 0.5 * b.T * b.T * G;
  Phi.block<3, 3>(I::kPosition, I::kVelocity) = b.T * Eigen::Matrix3d::Identity();
  Phi.block<3, 3>(I::kPosition, I::kBiasGyro) = -G * b.Q - b.R - b.S;
  Phi.block<3, 3>(I::kPosition, I::kBiasAccel) = -b.B;
  return Phi;
}

ImuErrorMatrix errorDynamicsAt(const ImuState& x, const Eigen::Vector3d& g_a) {
  ImuErrorMatrix F;
  imuErrorDynamics(x, g_a, &F);
  return F;
}

}  // namespace

std::vector<ImuErrorMatrix> imuStateTransitions(const ImuNominalTrajectory& trajectory) {
  trajectory.validate();
  std::vector<ImuErrorMatrix> out;
  out.reserve(trajectory.states.size());
  out.push_back(ImuErrorMatrix::Identity());
  ClosedFormBlocks blocks;
  for (std::size_t k = 0; k < trajectory.samples.size(); ++k) {
    accumulateInterval(blocks, trajectory.states[k], trajectory.samples[k], trajectory.intervalDuration(k),
                       trajectory.g_a);
    out.push_back(transitionFromBlocks(blocks, trajectory.g_a));
  }
  return out;
}

std::vector<ImuErrorMatrix> imuStateTransitionsIntegrated(const ImuNominalTrajectory& trajectory, int substeps) {
  trajectory.validate();
  if (substeps < 1) throw InvalidArgument("imuStateTransitionsIntegrated: substeps must be >= 1");
  std::vector<ImuErrorMatrix> out;
  out.reserve(trajectory.states.size());
  ImuErrorMatrix Phi = ImuErrorMatrix::Identity();
  out.push_back(Phi);
  const Eigen::Vector3d& g = trajectory.g_a;
  for (std::size_t k = 0; k < trajectory.samples.size(); ++k) {
    const ImuState& xk = trajectory.states[k];
    const ImuSample& u = trajectory.samples[k];
    const double dt = trajectory.intervalDuration(k) / substeps;
    // Classic RK4 on Phi_dot = F_c(t) Phi, F_c on the exact nominal at t, t + dt/2, t + dt.
    ImuErrorMatrix F0 = errorDynamicsAt(xk, g);
    for (int j = 0; j < substeps; ++j) {
      const double t = j * dt;
      const ImuErrorMatrix Fm = errorDynamicsAt(propagateImuState(xk, u, t + 0.5 * dt, g), g);
      const ImuErrorMatrix F1 = errorDynamicsAt(propagateImuState(xk, u, t + dt, g), g);
      const ImuErrorMatrix k1 = F0 * Phi;
      const ImuErrorMatrix k2 = Fm * (Phi + 0.5 * dt * k1);
      const ImuErrorMatrix k3 = Fm * (Phi + 0.5 * dt * k2);
      const ImuErrorMatrix k4 = F1 * (Phi + dt * k3);
      Phi += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
      F0 = F1;
    }
    out.push_back(Phi);
  }
  return out;
}

ImuErrorMatrix imuIntervalTransition(const ImuState& x, const ImuSample& u, double dt_s, const Eigen::Vector3d& g_a) {
  if (!(dt_s >= 0.0)) throw InvalidArgument("imuIntervalTransition: dt must be >= 0");
  ClosedFormBlocks blocks;
  accumulateInterval(blocks, x, u, dt_s, g_a);
  return transitionFromBlocks(blocks, g_a);
}

}  // namespace obscal
