// Where a new IMU keyframe's state starts, before the solve moves it (calibrator.cpp places it).
//
// Contract
//   The first keyframe starts at the attitude C_ao C_ob(t_k) dead-reckoned from the gyro, at rest
//   at the origin. A later one starts where the global measurement puts it (its pose, or its
//   position at the propagated attitude), with the velocity of the path between the keyframes
//   corrected by half the propagated velocity change (exact for constant acceleration), and the
//   previous biases. Against an odometry sensor (PoseResiduals::kIncrements, no pose in the
//   window's world) it starts at the IMU's prediction once the window has been solved, before that
//   (or across a gap) at the previous keyframe's state moved by the sensor's increment. After a
//   gap in the IMU data the increment is empty: no increment ties the keyframe to the previous one.
//   The caller refuses a keyframe inside a gap (imu.gapBetween(t_k, t_k)).
#pragma once

#include <memory>

#include "global_sensor_model.h"
#include "imu_stream.h"
#include "sliding_window.h"
#include "obscal/calib/calibrator_options.h"
#include "obscal/stm/imu_preintegration.h"
#include "obscal/stm/imu_state.h"

namespace obscal::detail {

struct ImuKeyframeStart {
  ImuState x;
  std::shared_ptr<ImuPreintegration> increment;  // from the previous keyframe; empty for the first or after a gap
};

ImuKeyframeStart imuKeyframeStart(const ImuStream& imu, const SlidingWindow& window, const GlobalSensorModel& model,
                                  const CalibratorOptions& options, const SO3& C_ao, const GlobalMeasurement& m,
                                  Timestamp t_k);

}  // namespace obscal::detail
