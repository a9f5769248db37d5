// A Kalibr-style camera-IMU calibration motion: the rig waved in front of a calibration target,
// the camera c always looking at the target, as a body (IMU) Motion for sensor_streams.h.
//
// Contract
//   makeTargetMotion(options, T_bc) validates the options (throws InvalidArgument naming the field)
//   and returns the body motion T_ab(s) = T_tc(s) T_bc^-1 of an IMU b rigidly carrying a camera c
//   whose pose T_tc(s) follows the curve below, so that the camera's pose at c time t_c is exactly
//   stateAt(t_c, tau_bc).T_ab * T_bc = T_tc(s) at s = t_c + tau_bc - startTime() (sensor_streams.h),
//   whatever T_bc and tau_bc: the camera keeps the target in view for every extrinsic. Like every
//   Motion, stateAt is closed form with exact analytic derivatives; the same options give the same
//   motion bit for bit.
//
// The world a of the recording is the target frame t (calibration_target.h: the target in z = 0,
// its printed face towards +z). With p0 the centre of the target's corners, C_look the attitude of
// a camera at p0 + distance_m z_t looking at p0 (target_renderer.h cameraLookingAt: optical axis
// -z_t, image right = target x), and e3 the camera's optical axis:
//   C_tc(s) = C_look Rz(roll(s)) Ry(yaw(s)) Rx(pitch(s))     (rotations about the camera's own axes)
//   r_ct_t(s) = p0 - d(s) C_tc(s) e3 + w(s)                  (on the optical axis, d(s) from p0, plus w)
// roll, yaw, pitch: sums of two sinusoids of total amplitude <= angle_amplitude_rad; d(s) =
// distance_m + sinusoids of amplitude distance_amplitude_m; w(s): per target axis sinusoids of
// amplitude wander_amplitude_m. Frequencies uniform in [min_frequency_hz, max_frequency_hz], phases
// uniform, all drawn from seed. Tilting the optical axis by yaw and pitch swings the camera
// sideways by d sin(angle) (0.38 m at 0.9 m and 25 deg): the translation of the wave.
//   one_axis (the degenerate variant, "a recording without rotation about two axes"): yaw = pitch =
//   0, so C_tc(s) = C_look Rz(roll(s)): the optical axis stays -z_t and the camera turns about it
//   alone; the translation keeps d(s) and w(s) (3-axis). The body then rotates about the one fixed
//   body axis C_bc e3 (world axis -z_t): omega_ba_b(s) = roll'(s) C_bc e3, a constant direction.
//
// The body's derivatives follow from the camera's (T_cb = T_bc^-1 = (C_cb, r_bc_c) constant):
//   C_ab = C_tc C_cb, omega_ba_b = C_bc omega_c, alpha_ba_b = C_bc alpha_c,
//   r_ba_a = r_ct_t + C_tc r_bc_c, v = v_c + C_tc (omega_c x r_bc_c),
//   a = a_c + C_tc (alpha_c x r_bc_c + omega_c x (omega_c x r_bc_c)).
// The returned Motion has type() kGeneral and no constraints() in motion_type.h's sense (whose
// fixed rotation axis must be the same vector in a and b); rotationAxis() is -z_t, the one-axis
// variant's world rotation axis (C_ab(s) C_ab(0)^T = Exp(angle (-z_t))).
#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "obscal/core/se3.h"
#include "obscal/core/time.h"
#include "obscal/models/calibration_target.h"
#include "obscal/simulation/motion.h"

namespace obscal {
namespace simulation {

// Every length, amplitude and frequency finite and > 0 (wander and distance amplitudes >= 0),
// min_frequency_hz <= max_frequency_hz, distance_amplitude_m < distance_m.
struct TargetMotionOptions {
  double duration_s = 60.0;
  Timestamp start_time_ns = 1'700'000'000LL * kNanosecondsPerSecond;
  Eigen::Vector3d target_centre_t = Eigen::Vector3d::Zero();  // p0; see targetCentre()
  double distance_m = 0.9;
  double distance_amplitude_m = 0.15;
  double angle_amplitude_rad = 0.42;  // 24 deg
  double wander_amplitude_m = 0.08;
  double min_frequency_hz = 0.2;
  double max_frequency_hz = 0.6;
  bool one_axis = false;
  std::uint32_t seed = 1;
};

// The centre of the target's corners (z = 0): where the camera looks.
Eigen::Vector3d targetCentre(const CalibrationTarget& target);

Motion makeTargetMotion(const TargetMotionOptions& options, const SE3& T_bc);

}  // namespace simulation
}  // namespace obscal
