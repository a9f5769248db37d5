// Analytic null directions of the IMU configurations D (IMU + global pose), E (IMU + global
// position) and F (IMU + local odometry), in the columns of imu_sensor_systems.h (physical units),
// each with its NullDirectionKind (null_directions.h). Derivation: docs/derivations.md (D89)-(D97),
// Table 2 of docs/observability.md; verified against the numerical nullspace and by nonlinear
// simulation in test/observability/imu_gate_test.cpp.
//
// Every null direction of D is a symmetry (D89): the perturbed body trajectory
// T'(s) = T(s + delta) DeltaT, DeltaT = (Exp(eps), dp) a constant change of the body frame against the
// extrinsic, is again an IMU trajectory of the same readings with biases b + db and gravity g + dg
// iff, along the window (omega, f the body rate and specific force, alpha = d omega/dt),
//   (G)  delta alpha + omega x eps = -db_gyro                            (constant)
//   (A)  delta df/dt - eps x f - C^T dg + (alpha^x + omega^x omega^x) dp = -db_accel   (constant)
// and its column vector is (D89), at the window start (r_0 = 0):
//   dphi = C_0 (eps + delta omega_0), dv = delta a_0 + C_0 (omega_0 x dp) - dphi x v_0,
//   dr = delta v_0 + C_0 dp, db_gyro = -omega_0 x eps, db_accel = eps x f_0 + C_0^T dg - omega_0^x omega_0^x dp,
//   dtheta = E^T (g x dg)/|g|^2, dphi_c = -eps, dr_c = -dp, dtau = -delta.
// The solutions per motion (the rules of D90-D94, k_b the body axis of a fixed-axis rotation,
// k_a = C_0 k_b; "vertical"/"horizontal" within sin(0.5 deg) of gravity / normal to it):
//   no rotation:                    dp = e_i (kImuPositionAlongBodyAxis, D90), dg = E e_j (kGravityTiltAgainstAccelBias, D90)
//   constant IMU input (omega, f):  eps = e_i (kAttitudeAgainstExtrinsicRotation, D91), delta = 1 (kTimeOffsetAtConstantInput, D91)
//   fixed axis, rotating:           dp = k_b (kImuPositionAlongRotationAxis, D92); horizontal axis: dg = k_a (kGravityTiltAboutRotationAxis, D92)
//   constant rate, rotating:        dp = e_i (kLeverArmAtConstantRate, D93) instead of dp = k_b
//   fixed axis, no translation or constant body acceleration, input not constant:
//                                   eps = k_b, dg = k_a x g (kTurnAboutRotationAxis, D94)
// E (D95): gravity is known, so the symmetries with dg = 0, mapped to (IMU error, dr_c + dphi_c x r_cb_b,
// dtau) as D61; plus, without rotation at a constant specific force f_0, a gyro bias along f_0
// (kHeadingDriftAboutSpecificForce: db_gyro = f_0/|f_0|, dv = C_0 (db_gyro x r_cb_b)).
// F (D96): the increments do not see the world: every D symmetry with the gravity change dg made
// by a world rotation w = (dg x g)/|g|^2 (dphi += w), plus always the world yaw (dphi = g/|g|,
// kOdometryWorldYaw) and position (dr = e_i, kOdometryWorldPosition).
// A direction is exact when its rule's condition holds exactly, approximate within the tolerances.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "obscal/core/se3.h"
#include "obscal/observability/imu_sensor_systems.h"
#include "obscal/observability/motion_classes.h"
#include "obscal/observability/null_directions.h"

namespace obscal {

// Whether the IMU's input is constant over the window (first state to last measurement): body rate
// u_gyro - b_gyro within tolerances.rotation_rad accumulated over the window (max |omega_k - omega_0| T),
// specific force u_acc - b_accel within tolerances.translation_m (max |f_k - f_0| T^2 / 2).
// InvalidArgument for invalid tolerances or a malformed trajectory.
struct ImuInputConstancy {
  bool constant_rate = false;
  bool constant_specific_force = false;
  bool constant() const { return constant_rate && constant_specific_force; }
};
ImuInputConstancy classifyImuInput(const ImuSensorWindow& window, const MotionTolerances& tolerances);

// The classification of measurementsAsMotion(window) with MotionClass::kConstantImuInput added when
// the input is constant (what the IMU configurations' null directions are chosen by).
MotionClassification classifyImuWindow(const ImuSensorWindow& window, const MotionTolerances& tolerances);

std::vector<NullDirection> imuPoseNullDirections(const ImuSensorWindow& window, const MotionClassification& classification,
                                                 const MotionTolerances& tolerances);
std::vector<NullDirection> imuPositionNullDirections(const ImuSensorWindow& window,
                                                     const MotionClassification& classification,
                                                     const Eigen::Vector3d& r_cb_b, const MotionTolerances& tolerances);
std::vector<NullDirection> imuOdometryNullDirections(const ImuSensorWindow& window,
                                                     const MotionClassification& classification,
                                                     const MotionTolerances& tolerances);

}  // namespace obscal
