// Closed-form body motions for the observability tests, with exact derivatives.
//
// A motion is a rotation part C_ab(t) with its body rate omega_ba_b(t) and a position part r_ba_a(t)
// with v_ba_a(t) and a_ba_a(t), each given analytically (no finite differences), so that a
// constraint such as "constant rotation" holds to rounding and structural nullity is exact.
// sample() returns the MotionSample window of the observability library at `count` equally spaced
// times over [0, duration_s].
#pragma once

#include <cmath>
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "obscal/core/se3.h"
#include "obscal/core/so3.h"
#include "obscal/observability/motion_sample.h"

namespace obscal::test {

struct RotationState {
  SO3 C_ab;
  Eigen::Vector3d omega_ba_b = Eigen::Vector3d::Zero();
};

struct PositionState {
  Eigen::Vector3d r_ba_a = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_ba_a = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_ba_a = Eigen::Vector3d::Zero();
};

struct AnalyticMotion {
  std::function<RotationState(double)> rotation;
  std::function<PositionState(double)> position;

  std::vector<MotionSample> sample(double duration_s, int count) const {
    std::vector<MotionSample> window;
    for (int i = 0; i < count; ++i) {
      const double t = duration_s * i / (count - 1);
      const RotationState R = rotation(t);
      const PositionState P = position(t);
      MotionSample s;
      s.t_ns = fromSeconds(t);
      s.T_ab = SE3(R.C_ab, P.r_ba_a);
      s.twist.omega_ba_b = R.omega_ba_b;
      s.twist.v_ba_b = R.C_ab.matrix().transpose() * P.v_ba_a;
      window.push_back(s);
    }
    return window;
  }
};

// --- rotation parts ---

inline std::function<RotationState(double)> fixedRotation(const SO3& C0) {
  return [C0](double) { return RotationState{C0, Eigen::Vector3d::Zero()}; };
}

// C = C0 Exp(theta(t) k_b) with theta = rate t + amp sin(2 t): one fixed body axis, varying rate.
inline std::function<RotationState(double)> oneAxisRotation(const SO3& C0, const Eigen::Vector3d& k_b, double rate,
                                                             double amp) {
  const Eigen::Vector3d k = k_b.normalized();
  return [C0, k, rate, amp](double t) {
    const double theta = rate * t + amp * std::sin(2.0 * t);
    const double theta_dot = rate + 2.0 * amp * std::cos(2.0 * t);
    return RotationState{C0 * SO3::Exp(theta * k), theta_dot * k};
  };
}

// C = C0 Exp(omega_b t): constant body rate.
inline std::function<RotationState(double)> constantRate(const SO3& C0, const Eigen::Vector3d& omega_b) {
  return [C0, omega_b](double t) { return RotationState{C0 * SO3::Exp(omega_b * t), omega_b}; };
}

// C = Exp(phi(t)) with phi a sum of sinusoids per axis: rotation about all three axes, varying rate.
// omega_b = J_r(phi) phi_dot, because d/dt Exp(phi) = Exp(phi) (J_r(phi) phi_dot)^x.
inline std::function<RotationState(double)> generalRotation() {
  return [](double t) {
    const Eigen::Vector3d phi(0.6 * std::sin(0.9 * t) + 0.1, 0.5 * std::sin(1.3 * t + 1.0) - 0.2,
                              0.4 * t + 0.7 * std::sin(0.7 * t + 2.0));
    const Eigen::Vector3d phi_dot(0.54 * std::cos(0.9 * t), 0.65 * std::cos(1.3 * t + 1.0),
                                  0.4 + 0.49 * std::cos(0.7 * t + 2.0));
    return RotationState{SO3::Exp(phi), SO3::rightJacobian(phi) * phi_dot};
  };
}

// --- position parts ---

inline std::function<PositionState(double)> noTranslation(const Eigen::Vector3d& r0) {
  return [r0](double) { return PositionState{r0, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()}; };
}

// r = r0 + sum of sinusoids per axis (axes where `axes` is 0 stay at r0): 3-axis, accelerating.
inline std::function<PositionState(double)> wavyTranslation(const Eigen::Vector3d& r0,
                                                            const Eigen::Vector3d& axes = Eigen::Vector3d::Ones()) {
  return [r0, axes](double t) {
    const Eigen::Array3d amp(2.0, 1.5, 1.0), w(0.5, 0.8, 1.1), ph(0.0, 1.0, 2.0);
    PositionState s;
    for (int i = 0; i < 3; ++i) {
      s.r_ba_a(i) = r0(i) + axes(i) * (amp(i) * std::sin(w(i) * t + ph(i)) + 0.3 * t);
      s.v_ba_a(i) = axes(i) * (amp(i) * w(i) * std::cos(w(i) * t + ph(i)) + 0.3);
      s.a_ba_a(i) = -axes(i) * amp(i) * w(i) * w(i) * std::sin(w(i) * t + ph(i));
    }
    return s;
  };
}

// r = r0 + f(t) k with f = speed t + 0.8 sin(1.2 t): one axis, varying speed.
inline std::function<PositionState(double)> lineTranslation(const Eigen::Vector3d& r0, const Eigen::Vector3d& k,
                                                            double speed) {
  const Eigen::Vector3d u = k.normalized();
  return [r0, u, speed](double t) {
    return PositionState{r0 + (speed * t + 0.8 * std::sin(1.2 * t)) * u, (speed + 0.96 * std::cos(1.2 * t)) * u,
                         -1.152 * std::sin(1.2 * t) * u};
  };
}

// r = r0 + v t.
inline std::function<PositionState(double)> constantVelocity(const Eigen::Vector3d& r0, const Eigen::Vector3d& v) {
  return [r0, v](double t) { return PositionState{r0 + v * t, v, Eigen::Vector3d::Zero()}; };
}

// A constant body twist (omega_b, v_b) from T0: T(t) = T0 Exp((omega_b t, v_b t)), a helix.
inline AnalyticMotion constantTwist(const SE3& T0, const Eigen::Vector3d& omega_b, const Eigen::Vector3d& v_b) {
  AnalyticMotion m;
  m.rotation = constantRate(T0.rotation(), omega_b);
  m.position = [T0, omega_b, v_b](double t) {
    SE3::Tangent xi;
    xi << omega_b * t, v_b * t;
    const SE3 T = T0 * SE3::Exp(xi);
    const Eigen::Matrix3d C = T.rotation().matrix();
    return PositionState{T.translation(), C * v_b, C * omega_b.cross(v_b)};
  };
  return m;
}

}  // namespace obscal::test
