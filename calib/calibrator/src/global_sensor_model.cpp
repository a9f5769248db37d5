#include "global_sensor_model.h"

namespace obscal::detail {

std::unique_ptr<GlobalSensorModel> GlobalSensorModel::make(const CalibratorOptions& options) {
  return options.global_kind == GlobalSensorKind::kPosition ? makePositionSensorModel(options)
                                                            : makePoseSensorModel(options);
}

Trajectory globalTrajectory(const GlobalMeasurements& globals) {
  std::vector<StampedPose> poses;
  for (const GlobalMeasurement& m : globals) poses.push_back({m.t_c_ns, m.T_ac});
  return Trajectory(std::move(poses));
}

int GlobalSensorModel::calibrationTangentSize() {
  int n = 0;
  for (const Block& b : calibrationBlocks()) n += b.tangent_size;
  return n;
}

}  // namespace obscal::detail
