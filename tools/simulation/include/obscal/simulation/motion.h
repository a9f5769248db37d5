// Smooth analytic body trajectories T_ab(t) with exact derivatives, one per MotionType.
//
// Contract
//   makeMotion validates its options (throws InvalidArgument naming the field) and returns a Motion
//   whose stateAt(t) is a closed-form function of time: the pose, the body angular velocity and
//   acceleration, and the world velocity and acceleration are exact analytic derivatives of one
//   another (no finite differences anywhere). stateAt is defined for every t; the span
//   [startTime(), endTime()] only bounds the sensor streams (sensor_streams.h). The same options
//   (including seed) give the same motion, bit for bit.
//
// Conventions (docs/conventions.md): a world, b body. C_ab maps b-components to a-components,
//   dC_ab/dt = C_ab (omega_ba_b)^x, r_ba_a is the position of b in a, v_ba_a = dr_ba_a/dt,
//   a_ba_a = dv_ba_a/dt, alpha_ba_b = d(omega_ba_b)/dt. Time: s = t - startTime() in seconds.
//
// The motions (k_rot = rotationAxis(), k_trans = translationAxis(); "3-axis r(s)" is a sum of
// sinusoids per world axis, amplitude translation_amplitude_m, frequencies and phases drawn from
// seed; "theta(s)" = angular_rate_rad_s s + sinusoids of amplitude angle_amplitude_rad, so the rate
// varies; C0 = Exp(angle_amplitude_rad k_rot) is the fixed attitude of the rotation-free types).
// Constraints are those of motion_type.h; every motion satisfies exactly the ones listed (for
// generic axes and seeds), and Motion::constraints() returns them:
//   general                  C = Rz(psi(s)) Ry(theta(s)) Rx(phi(s)) (angles: sinusoids about a linear
//                            yaw drift), 3-axis r(s).                       Constraints: none.
//   one-axis-rotation        C = Exp(theta(s) k_rot), 3-axis r(s) (includes translation along k_rot).
//                                                     kFixedRotationAxis.
//   constant-angular-linear-velocity  C = Exp(w s k_rot), w = angular_rate_rad_s, constant body
//                            velocity v_b of norm speed_m_s, tilted 30 deg out of the plane normal to
//                            k_rot, r(0) = 0: a helix about k_rot.
//                                                     kFixedRotationAxis, kConstantAngularVelocity,
//                                                     kConstantBodyVelocity, kConstantBodyAcceleration
//                                                     (a_b = omega x v_b).
//   constant-rotation        C = C0, 3-axis r(s).     kConstantRotation, kFixedRotationAxis,
//                                                     kConstantAngularVelocity.
//   one-axis-translation     C = C0, r = f(s) k_trans with f = speed_m_s s + sinusoids.
//                                                     kConstantRotation, kFixedRotationAxis,
//                                                     kConstantAngularVelocity, kOneAxisTranslation,
//                                                     and kPlanarTranslation iff k_trans is normal to k_rot.
//   constant-velocity        C = C0, r = speed_m_s s k_trans.
//                                                     kConstantRotation, kFixedRotationAxis,
//                                                     kConstantAngularVelocity, kConstantBodyVelocity,
//                                                     kConstantWorldVelocity, kOneAxisTranslation,
//                                                     kConstantBodyAcceleration, kConstantWorldAcceleration,
//                                                     and kPlanarTranslation iff k_trans is normal to k_rot.
//   rotation-only            C = Exp(theta(s) k_rot), r = 0.
//                                                     every constraint except kConstantRotation and
//                                                     kConstantAngularVelocity.
//   constant-angular-velocity  C = Exp(w s k_rot), r = 0.
//                                                     every constraint except kConstantRotation.
//   static                   C = C0, r = 0.           every constraint.
//   constant-acceleration    C = C0, r = v0 s + a s^2 / 2 with a = acceleration_m_s2 k_trans and v0 of
//                            norm speed_m_s in a direction drawn from seed.
//                                                     kConstantRotation, kFixedRotationAxis,
//                                                     kConstantAngularVelocity, kConstantBodyAcceleration,
//                                                     kConstantWorldAcceleration (plus kOneAxisTranslation /
//                                                     kPlanarTranslation should v0 happen to be parallel to a /
//                                                     a and v0 normal to k_rot).
//   planar                   C = Exp(theta(s) k_rot) (yaw only), r = x(s) e1 + y(s) e2 with e1, e2 a
//                            basis of the plane normal to k_rot (height along k_rot stays 0). No
//                            non-holonomic constraint: the body may slip sideways.
//                                                     kFixedRotationAxis, kPlanarTranslation.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "obscal/core/se3.h"
#include "obscal/core/time.h"
#include "obscal/simulation/motion_type.h"

namespace obscal {
namespace simulation {

// Every field must be finite; lengths, rates and amplitudes strictly positive (so that each type
// really moves as documented); axes non-zero (they are normalised).
struct MotionOptions {
  double duration_s = 30.0;
  // Body time of s = 0. Default: a plausible Unix epoch (2023-11-14), so that every stamp is positive
  // and representable in ROS messages even with a time offset.
  Timestamp start_time_ns = 1'700'000'000LL * kNanosecondsPerSecond;
  Eigen::Vector3d rotation_axis_a = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d translation_axis_a = Eigen::Vector3d::UnitX();
  double angle_amplitude_rad = 0.5;
  double angular_rate_rad_s = 0.3;
  double translation_amplitude_m = 2.0;
  double speed_m_s = 1.0;
  double acceleration_m_s2 = 0.2;
  std::uint32_t seed = 1;
};

// The kinematic state of the body at one instant. All derivatives are with respect to time in seconds.
struct KinematicState {
  SE3 T_ab;                                               // (C_ab, r_ba_a)
  Eigen::Vector3d omega_ba_b = Eigen::Vector3d::Zero();   // dC_ab/dt = C_ab omega^x
  Eigen::Vector3d alpha_ba_b = Eigen::Vector3d::Zero();   // d omega_ba_b / dt
  Eigen::Vector3d v_ba_a = Eigen::Vector3d::Zero();       // d r_ba_a / dt
  Eigen::Vector3d a_ba_a = Eigen::Vector3d::Zero();       // d v_ba_a / dt

  Eigen::Vector3d v_ba_b() const { return T_ab.rotation().matrix().transpose() * v_ba_a; }
  Eigen::Vector3d a_ba_b() const { return T_ab.rotation().matrix().transpose() * a_ba_a; }
};

namespace detail {
class MotionModel;  // the closed-form curve behind a Motion (src/motion_model.h)
}
struct TargetMotionOptions;  // target_motion.h

class Motion {
 public:
  MotionType type() const { return type_; }
  const MotionOptions& options() const { return options_; }
  Timestamp startTime() const { return options_.start_time_ns; }
  Timestamp endTime() const { return options_.start_time_ns + fromSeconds(options_.duration_s); }
  // Unit vectors k_rot and k_trans of the constraints (the normalised option axes).
  const Eigen::Vector3d& rotationAxis() const { return rotation_axis_a_; }
  const Eigen::Vector3d& translationAxis() const { return translation_axis_a_; }

  // The state at the instant t_ns + shift_s. The shift is added in seconds after subtracting
  // startTime() in integers, so a sub-nanosecond time offset is not rounded away.
  KinematicState stateAt(Timestamp t_ns, double shift_s = 0.0) const;

  // Every constraint of motion_type.h this motion satisfies, in enum order.
  const std::vector<Constraint>& constraints() const { return constraints_; }
  bool satisfies(Constraint constraint) const;

 private:
  friend Motion makeMotion(MotionType type, const MotionOptions& options);
  friend Motion makeTargetMotion(const TargetMotionOptions& options, const SE3& T_bc);
  Motion(MotionType type, const MotionOptions& options, std::shared_ptr<const detail::MotionModel> model);

  MotionType type_;
  MotionOptions options_;
  Eigen::Vector3d rotation_axis_a_;
  Eigen::Vector3d translation_axis_a_;
  std::shared_ptr<const detail::MotionModel> model_;
  std::vector<Constraint> constraints_;
};

// Throws InvalidArgument naming the offending option.
Motion makeMotion(MotionType type, const MotionOptions& options = MotionOptions());

}  // namespace simulation
}  // namespace obscal
