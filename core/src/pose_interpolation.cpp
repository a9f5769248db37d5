#include "obscal/core/pose_interpolation.h"

namespace obscal {
namespace {

Eigen::Vector3d segmentVelocity(const StampedPose& a, const StampedPose& b) {
  return (b.T_ab.translation() - a.T_ab.translation()) / toSeconds(b.t_ns - a.t_ns);
}

}  // namespace

Eigen::Vector3d knotVelocityWorld(const StampedPose* previous, const StampedPose& knot, const StampedPose* next) {
  if (!previous) return segmentVelocity(knot, *next);
  if (!next) return segmentVelocity(*previous, knot);
  const double h_minus = toSeconds(knot.t_ns - previous->t_ns);
  const double h_plus = toSeconds(next->t_ns - knot.t_ns);
  const double w_plus = h_minus / (h_plus + h_minus);
  const double w_minus = h_plus / (h_plus + h_minus);
  return w_plus * segmentVelocity(knot, *next) + w_minus * segmentVelocity(*previous, knot);
}

Eigen::Vector3d hermitePosition(const Eigen::Vector3d& r_a, const Eigen::Vector3d& v_a, const Eigen::Vector3d& r_b,
                                const Eigen::Vector3d& v_b, double alpha, double h) {
  const double a = alpha;
  const double a2 = a * a;
  const double a3 = a2 * a;
  return (2 * a3 - 3 * a2 + 1) * r_a + (a3 - 2 * a2 + a) * h * v_a + (-2 * a3 + 3 * a2) * r_b + (a3 - a2) * h * v_b;
}

SE3 interpolatePose(const StampedPose& a, const Eigen::Vector3d& v_a, const StampedPose& b, const Eigen::Vector3d& v_b,
                    Timestamp t_ns) {
  const Timestamp dt = b.t_ns - a.t_ns;
  const double alpha = static_cast<double>(t_ns - a.t_ns) / static_cast<double>(dt);
  const SO3& C0 = a.T_ab.rotation();
  const SO3 C = C0 * SO3::Exp(alpha * (C0.inverse() * b.T_ab.rotation()).Log());
  return SE3(C, hermitePosition(a.T_ab.translation(), v_a, b.T_ab.translation(), v_b, alpha, toSeconds(dt)));
}

}  // namespace obscal
