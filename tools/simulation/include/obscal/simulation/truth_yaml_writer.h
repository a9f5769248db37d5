// Ground-truth YAML of a simulated data set (written with yaml-cpp).
//
// Keys (Kalibr-style where Kalibr has one):
//   motion_type: <motionTypeName>, motion_description, constraints: [constraintName...]
//   duration_s, start_time_ns, seed
//   T_body_sensor: 4x4 row-major list of rows, T_bc (pose of sensor c in the body frame)
//   extrinsic: {q_body_sensor_xyzw: [x, y, z, w], r_body_sensor: [x, y, z]}  (C_bc and r_cb_b)
//   timeshift_sensor_body: tau_bc in seconds, t_body = t_sensor + shift
//   rates_hz: {local_pose, global_pose, global_position, imu}
//   noise: {local_pose: {rotation_rad: [3], position_m: [3]}, global_pose: {...},
//           global_position: {position_m: [3]},
//           imu: {gyroscope_noise_density, gyroscope_random_walk, accelerometer_noise_density,
//                 accelerometer_random_walk, initial_gyro_bias: [3], initial_accel_bias: [3]}}
//   geodetic_origin: {latitude_deg, longitude_deg, altitude_m}
//   motion_options: {rotation_axis, translation_axis, angle_amplitude_rad, angular_rate_rad_s,
//                    translation_amplitude_m, speed_m_s, acceleration_m_s2}
// Doubles are the shortest text that reads back exactly. Written atomically; throws obscal::Error on I/O failure.
#pragma once

#include <string>

#include "obscal/simulation/scenario.h"

namespace obscal {
namespace simulation {

// The document as text (what writeTruthYaml writes).
std::string truthYaml(const Scenario& scenario, const Motion& motion);

void writeTruthYaml(const std::string& path, const Scenario& scenario, const Motion& motion);

}  // namespace simulation
}  // namespace obscal
