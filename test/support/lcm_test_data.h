// The simulated data set the LCM tests and the benchmark replay, as a time-ordered list of LCM
// events (channel + encoded bytes), optionally with the faults a live system meets.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "obscal/core/se3.h"
#include "obscal/core/time.h"

namespace obscal::test {

// General motion (every parameter observable), the calibrator tests' truth and noise.
struct LcmCase {
  double duration_s = 30.0;
  double local_rate_hz = 100.0;
  double global_rate_hz = 20.0;
  SE3 T_bc = SE3(SO3::Exp(Eigen::Vector3d(0.2, -0.3, 0.35)), Eigen::Vector3d(0.12, -0.05, 0.2));
  double tau_bc_s = 0.03;
  SE3 T_oa = SE3(SO3::Exp(Eigen::Vector3d(0.0, 0.0, 1.1)), Eigen::Vector3d(3.0, -2.0, 0.5));
  double local_rotation_sigma_rad = 2e-4;
  double local_position_sigma_m = 5e-4;
  double global_rotation_sigma_rad = 2e-3;
  double global_position_sigma_m = 5e-3;
  std::uint32_t seed = 1;
};

// Faults spread evenly through the local stream (and the global one for the global faults).
struct Faults {
  int garbage_local = 0;           // random bytes on the local channel
  int garbage_global = 0;          // random bytes on the global channel
  int out_of_order_local = 0;      // a local pose re-sent with the stamp of the one before
  int invalid_rotation_local = 0;  // a decodable local pose whose quaternion is zero
  int bad_covariance_global = 0;   // a global pose whose covariance is not positive definite
  std::uint32_t seed = 7;
};

struct ReplayEvent {
  Timestamp t_ns = 0;  // stamp of the measurement (sensor clock); the fault's neighbour's for faults
  std::string channel;
  std::vector<std::uint8_t> data;
  bool global = false;
};

struct Channels {
  std::string local = "OBSCAL_LOCAL";
  std::string global = "OBSCAL_GLOBAL";
  std::string imu = "OBSCAL_IMU";
};

std::vector<ReplayEvent> buildEvents(const LcmCase& c, const Faults& faults = Faults(), const Channels& channels = Channels());

// The case with an IMU as the body: 200 Hz readings (EuRoC's ADIS16448 densities, small biases) on
// channels.imu instead of the local poses, and the global poses; imuEventsDensities() is a Kalibr
// imu.yaml of those densities.
std::vector<ReplayEvent> buildImuEvents(const LcmCase& c, const Channels& channels = Channels());
// The IMU case against the sensor's odometry instead of global poses (IMU configuration F): the
// body's odometry at global_rate_hz, drifting as a random walk, carried to the sensor (T_oa T_ab
// T_bc), stamped in the sensor's clock, in a world T_oa that is not gravity-aligned.
struct OdometryDrift {
  double rotation_rad_per_sqrt_s = 1e-3;
  double position_m_per_sqrt_s = 3e-3;
  SE3 T_oa = SE3(SO3::Exp(Eigen::Vector3d(0.06, -0.04, 1.1)), Eigen::Vector3d(3.0, -2.0, 0.5));
};
std::vector<ReplayEvent> buildImuOdometryEvents(const LcmCase& c, const OdometryDrift& drift = OdometryDrift(),
                                                const Channels& channels = Channels());
std::string imuEventsDensities();

// obscal_lcm_live options whose noise matches the case (see calibration_data.h: white
// pose noise sigma at both ends of an increment is a random walk of sqrt(2 rate) sigma per sqrt(s)).
std::vector<std::string> calibrationArguments(const LcmCase& c);

}  // namespace obscal::test
