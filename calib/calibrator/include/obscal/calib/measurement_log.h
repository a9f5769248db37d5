// The measurements a calibrator accepted, in arrival order per stream, and their replay.
//
// The engine keeps this log so that it can check the data against themselves (the split-half
// consistency check, consistency_check.h) whichever front end fed it: the offline tool, the LCM
// tool and the ROS node then reach one verdict on the same data. Memory: about 120 bytes per local
// pose and 150 per global sample (plus 24 per corner of a target image) (1 h of 200 Hz odometry and 100 Hz global poses: ~140 MB).
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "obscal/calib/calibrator_options.h"
#include "obscal/core/se3.h"
#include "obscal/core/time.h"
#include "obscal/core/trajectory.h"
#include "obscal/models/corner_observation.h"
#include "obscal/stm/imu_state.h"

namespace obscal {

class Calibrator;

// One global measurement as received (the calibrator buffers and logs it in this form).
struct GlobalMeasurement {
  Timestamp t_c_ns = 0;
  SE3 T_ac;                                          // pose sensor
  Eigen::Vector3d r_ca_a = Eigen::Vector3d::Zero();  // position sensor
  Eigen::MatrixXd covariance;                        // empty: none was given
  // A camera against a target (PoseResiduals::kTargetCorners): the image's corners; T_ac then holds
  // the camera's pose from them (estimateTargetPose), which only initialises.
  std::vector<CornerObservation> corners;
};

struct MeasurementLog {
  GlobalSensorKind sensor = GlobalSensorKind::kPose;  // what the global samples hold
  BodySensorKind body = BodySensorKind::kOdometry;    // which of local / imu holds the body stream
  std::vector<StampedPose> local;     // T_ob
  std::vector<StampedImuSample> imu;  // raw gyro and accelerometer readings
  std::vector<GlobalMeasurement> global;
};

// How far a replay has come: the body samples (local poses or IMU samples) and global samples fed
// so far, of `total`.
struct ReplayProgress {
  std::size_t local = 0;
  std::size_t global = 0;
  std::size_t total = 0;
  bool last_was_global = false;  // the measurement just fed was a global sample
  std::size_t done() const { return local + global; }
};

// Feeds the log to `calibrator` in time order (a body sample before a global sample of the same
// stamp), as a live system receives them: the one replay of the tools, tests and benchmarks.
// `after_each(progress)` is called after each measurement (a progress bar, a live tool asking for
// estimates as it goes, a benchmark timing each call).
void replay(const MeasurementLog& log, Calibrator& calibrator,
            const std::function<void(const ReplayProgress&)>& after_each = {});

// The part of the log whose global samples fall in [begin, end); the body stream keeps `margin`
// on both sides so that every global sample can be placed at its body time.
MeasurementLog slice(const MeasurementLog& log, Timestamp begin, Timestamp end, Timestamp margin);

}  // namespace obscal
