#include "obscal/calib/measurement_log.h"

#include <limits>

#include "obscal/calib/calibrator.h"

namespace obscal {

void replay(const MeasurementLog& log, Calibrator& calibrator,
            const std::function<void(const ReplayProgress&)>& after_each) {
  ReplayProgress progress;
  const bool imu = log.body == BodySensorKind::kImu;
  const std::size_t body_size = imu ? log.imu.size() : log.local.size();
  progress.total = body_size + log.global.size();
  std::size_t& i = progress.local;
  std::size_t& j = progress.global;
  while (i < body_size || j < log.global.size()) {
    const Timestamp t_global = j < log.global.size() ? log.global[j].t_c_ns : std::numeric_limits<Timestamp>::max();
    progress.last_was_global = !(i < body_size && (imu ? log.imu[i].t_ns : log.local[i].t_ns) <= t_global);
    if (!progress.last_was_global) {
      if (imu) {
        calibrator.addImu(log.imu[i].t_ns, log.imu[i].sample);
      } else {
        calibrator.addLocalPose(log.local[i].t_ns, log.local[i].T_ab);
      }
      ++i;
    } else {
      const GlobalMeasurement& g = log.global[j];
      if (!g.corners.empty()) {
        calibrator.addTargetCorners(g.t_c_ns, g.corners);
      } else if (log.sensor == GlobalSensorKind::kPosition) {
        const Eigen::Matrix3d covariance = g.covariance.size() == 9 ? Eigen::Matrix3d(g.covariance) : Eigen::Matrix3d();
        calibrator.addGlobalPosition(g.t_c_ns, g.r_ca_a, g.covariance.size() == 9 ? &covariance : nullptr);
      } else {
        const Matrix6d covariance = g.covariance.size() == 36 ? Matrix6d(g.covariance) : Matrix6d();
        calibrator.addGlobalPose(g.t_c_ns, g.T_ac, g.covariance.size() == 36 ? &covariance : nullptr);
      }
      ++j;
    }
    if (after_each) after_each(progress);
  }
}

MeasurementLog slice(const MeasurementLog& log, Timestamp begin, Timestamp end, Timestamp margin) {
  MeasurementLog out;
  out.sensor = log.sensor;
  out.body = log.body;
  for (const StampedPose& p : log.local) {
    if (p.t_ns >= begin - margin && p.t_ns < end + margin) out.local.push_back(p);
  }
  for (const StampedImuSample& s : log.imu) {
    if (s.t_ns >= begin - margin && s.t_ns < end + margin) out.imu.push_back(s);
  }
  for (const GlobalMeasurement& g : log.global) {
    if (g.t_c_ns >= begin && g.t_c_ns < end) out.global.push_back(g);
  }
  return out;
}

}  // namespace obscal
