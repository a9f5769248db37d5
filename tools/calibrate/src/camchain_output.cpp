#include "camchain_output.h"

namespace obscal::tools {

io::KalibrCamera imucamCamera(const TargetImages& images, const CalibrationEstimate& estimate) {
  io::KalibrCamera camera = images.camera;
  camera.name = "cam0";
  camera.T_cam_imu = estimate.T_bc.inverse();
  camera.timeshift_cam_imu_s = estimate.tau_bc_s;
  camera.rostopic = images.rostopic;
  camera.T_cn_cnm1.reset();
  camera.cam_overlaps.clear();
  return camera;
}

}  // namespace obscal::tools
