// The result of a camera <-> IMU calibration (--images) as Kalibr's camchain-imucam.yaml
// (--camchain-out), which OpenVINS and VINS-Fusion read.
//
// Contract: the camera entry of the input camchain with its intrinsics, distortion and resolution
// unchanged, named cam0 (the file holds this one camera; Kalibr's writer requires cam0 first),
// T_cam_imu = T_bc^-1 (the estimate's T_bc is T_imu_cam), timeshift_cam_imu = tau_bc (the same sign:
// t_imu = t_cam + shift), rostopic the images' topic; T_cn_cnm1 and cam_overlaps, which relate it to
// cameras not in the file, are dropped. Parameters the data did not determine hold their prior, as in
// the result file, which says which are trusted.
#pragma once

#include "obscal/calib/calibration_result.h"
#include "obscal/io/kalibr_camchain.h"
#include "target_images.h"

namespace obscal::tools {

io::KalibrCamera imucamCamera(const TargetImages& images, const CalibrationEstimate& estimate);

}  // namespace obscal::tools
