#include "lcm_test_data.h"

#include <cmath>
#include <limits>
#include <random>

#include "obscal/lcm/message_conversion.h"
#include "obscal/simulation/scenario.h"

namespace obscal::test {
namespace {

template <typename Message>
std::vector<std::uint8_t> encode(const Message& m) {
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(m.getEncodedSize()));
  m.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  return bytes;
}

// Indices 1..n of n faults spread evenly over `count` items.
bool faultAt(std::size_t index, std::size_t count, int n, int& done) {
  if (done >= n) return false;
  const std::size_t next = (static_cast<std::size_t>(done) + 1) * count / (static_cast<std::size_t>(n) + 1);
  if (index != next) return false;
  ++done;
  return true;
}

simulation::Scenario scenarioOf(const LcmCase& c) {
  simulation::Scenario s;
  s.motion_type = simulation::MotionType::kGeneral;
  s.motion.duration_s = c.duration_s;
  s.extrinsic.T_bc = c.T_bc;
  s.extrinsic.tau_bc_s = c.tau_bc_s;
  s.local_pose.rate_hz = c.local_rate_hz;
  s.local_pose.noise.rotation_rad.setConstant(c.local_rotation_sigma_rad);
  s.local_pose.noise.position_m.setConstant(c.local_position_sigma_m);
  s.global_pose.rate_hz = c.global_rate_hz;
  s.global_pose.noise.rotation_rad.setConstant(c.global_rotation_sigma_rad);
  s.global_pose.noise.position_m.setConstant(c.global_position_sigma_m);
  s.seed = c.seed;
  return s;
}

}  // namespace

std::vector<ReplayEvent> buildEvents(const LcmCase& c, const Faults& f, const Channels& ch) {
  const simulation::SimulatedData data = simulation::simulate(scenarioOf(c));

  std::mt19937 rng(f.seed);
  std::uniform_int_distribution<int> byte(0, 255), length(1, 400);
  const auto garbage = [&](const std::string& channel, Timestamp t_ns, bool global) {
    ReplayEvent e{t_ns, channel, std::vector<std::uint8_t>(static_cast<std::size_t>(length(rng))), global};
    for (auto& b : e.data) b = static_cast<std::uint8_t>(byte(rng));
    return e;
  };

  std::vector<ReplayEvent> events;
  const auto& local = data.local_poses;
  const auto& global = data.global_poses;
  int garbage_local = 0, garbage_global = 0, out_of_order = 0, invalid = 0, bad_cov = 0;
  std::size_t i = 0, j = 0;
  while (i < local.size() || j < global.size()) {
    const Timestamp t_global = j < global.size() ? global[j].t_c_ns : std::numeric_limits<Timestamp>::max();
    if (i < local.size() && local[i].t_ns <= t_global) {
      const Timestamp t = local[i].t_ns;
      events.push_back({t, ch.local, encode(lcm_bridge::toMessage(t, c.T_oa * local[i].T_ab)), false});
      if (faultAt(i, local.size(), f.garbage_local, garbage_local)) events.push_back(garbage(ch.local, t, false));
      if (i > 0 && faultAt(i, local.size(), f.out_of_order_local, out_of_order)) {
        events.push_back({t, ch.local, encode(lcm_bridge::toMessage(local[i - 1].t_ns, c.T_oa * local[i - 1].T_ab)), false});
      }
      if (faultAt(i, local.size(), f.invalid_rotation_local, invalid)) {
        auto m = lcm_bridge::toMessage(t + 1, c.T_oa * local[i].T_ab);
        for (double& q : m.orientation_xyzw) q = 0.0;
        events.push_back({t, ch.local, encode(m), false});
      }
      ++i;
    } else {
      const Timestamp t = global[j].t_c_ns;
      if (faultAt(j, global.size(), f.bad_covariance_global, bad_cov)) {
        // Sent in place of the sample: the calibrator must reject it before it updates its clock.
        Matrix6d not_positive = -Matrix6d::Identity();
        events.push_back({t, ch.global, encode(lcm_bridge::toMessage(t, global[j].T_ac, &not_positive)), true});
      } else {
        events.push_back({t, ch.global, encode(lcm_bridge::toMessage(t, global[j].T_ac)), true});
      }
      if (faultAt(j, global.size(), f.garbage_global, garbage_global)) events.push_back(garbage(ch.global, t, true));
      ++j;
    }
  }
  return events;
}

namespace {

void setImuNoise(simulation::Scenario& s) {
  s.imu.noise = {1.6968e-04, 1.9393e-05, 2.0e-3, 3.0e-3, Eigen::Vector3d(0.003, -0.002, 0.001),
                 Eigen::Vector3d(0.03, -0.02, 0.04)};
}

// The IMU readings and the given sensor poses (T, stamp in the sensor's clock), merged in time order.
std::vector<ReplayEvent> imuAndSensorEvents(const std::vector<simulation::ImuSample>& imu,
                                            const std::vector<simulation::GlobalPoseSample>& sensor, const Channels& ch) {
  std::vector<ReplayEvent> events;
  std::size_t i = 0, j = 0;
  while (i < imu.size() || j < sensor.size()) {
    const Timestamp t_sensor = j < sensor.size() ? sensor[j].t_c_ns : std::numeric_limits<Timestamp>::max();
    if (i < imu.size() && imu[i].t_ns <= t_sensor) {
      const simulation::ImuSample& u = imu[i++];
      events.push_back({u.t_ns, ch.imu, encode(lcm_bridge::toMessage(lcm_bridge::ImuInput{u.t_ns, u.gyro_b, u.accel_b, {}, {}})), false});
    } else {
      const simulation::GlobalPoseSample& g = sensor[j++];
      events.push_back({g.t_c_ns, ch.global, encode(lcm_bridge::toMessage(g.t_c_ns, g.T_ac)), true});
    }
  }
  return events;
}

}  // namespace

std::vector<ReplayEvent> buildImuEvents(const LcmCase& c, const Channels& ch) {
  simulation::Scenario s = scenarioOf(c);
  setImuNoise(s);
  const simulation::SimulatedData data = simulation::simulate(s);
  return imuAndSensorEvents(data.imu, data.global_poses, ch);
}

std::vector<ReplayEvent> buildImuOdometryEvents(const LcmCase& c, const OdometryDrift& drift, const Channels& ch) {
  simulation::Scenario s = scenarioOf(c);
  setImuNoise(s);
  s.local_pose.rate_hz = c.global_rate_hz;
  s.local_pose.noise = {};
  s.local_pose.drift.rotation_rad.setConstant(drift.rotation_rad_per_sqrt_s);
  s.local_pose.drift.position_m.setConstant(drift.position_m_per_sqrt_s);
  const simulation::SimulatedData data = simulation::simulate(s);
  std::vector<simulation::GlobalPoseSample> odometry;
  const Timestamp tau = fromSeconds(c.tau_bc_s);
  for (const StampedPose& p : data.local_poses) odometry.push_back({p.t_ns - tau, drift.T_oa * p.T_ab * c.T_bc});
  return imuAndSensorEvents(data.imu, odometry, ch);
}

std::string imuEventsDensities() {
  return "accelerometer_noise_density: 2.0e-3\naccelerometer_random_walk: 3.0e-3\n"
         "gyroscope_noise_density: 1.6968e-04\ngyroscope_random_walk: 1.9393e-05\nupdate_rate: 200.0\n";
}

std::vector<std::string> calibrationArguments(const LcmCase& c) {
  const double k = std::sqrt(2.0 * c.global_rate_hz);
  return {"--local-rotation-noise",   std::to_string(k * c.local_rotation_sigma_rad),
          "--local-translation-noise", std::to_string(k * c.local_position_sigma_m),
          "--global-rotation-noise",  std::to_string(c.global_rotation_sigma_rad),
          "--global-translation-noise", std::to_string(c.global_position_sigma_m)};
}

}  // namespace obscal::test
