#include "global_sensor_model.h"

namespace obscal::detail {

std::unique_ptr<GlobalSensorModel> GlobalSensorModel::make(const CalibratorOptions& options) {
  return options.global_kind == GlobalSensorKind::kPosition ? makePositionSensorModel(options)
                                                            : makePoseSensorModel(options);
}

int GlobalSensorModel::calibrationTangentSize() {
  int n = 0;
  for (const Block& b : calibrationBlocks()) n += b.tangent_size;
  return n;
}

}  // namespace obscal::detail
