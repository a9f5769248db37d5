// obscal_calibrate's two streams, read with the shared input layer (obscal/io/stream_input.h) from
// files or a bag, the overlap check the time-offset search needs, and the log the engine replays.
// The body stream is the local odometry or an IMU (--imu, --imu-topic). With --images the sensor is a
// camera seeing a target (target_images.h); its IMU is --imu, --imu-topic in the bag, or the folder's
// imu0.csv (a folder without one, and no --imu, throws io::InputError naming the folder).
//
// Errors: io::InputError naming the file, topic or line (from the input layer), and for streams
// that cannot be calibrated against each other: streams whose time spans do not overlap even at the
// ends of the time-offset search range (both spans are printed).
#pragma once

#include <optional>

#include "calibrate_config.h"
#include "obscal/calib/measurement_log.h"
#include "obscal/io/stream_input.h"
#include "target_images.h"

namespace obscal::tools {

struct LoadedInput {
  BodySensorKind body = BodySensorKind::kOdometry;
  io::LoadedStream local;                // odometry poses T_ob (body kOdometry; else empty)
  std::optional<io::LoadedImuStream> imu;  // IMU readings (body kImu)
  io::LoadedStream global;  // poses T_ac, or positions r_ca_a
  GlobalSensorKind sensor = GlobalSensorKind::kPose;  // kPosition: the global stream holds positions
  // The sensor stream `global` is a local odometry against the IMU body (its increments only).
  bool sensor_is_odometry = false;
  // --images: the camera's detected target corners; `global` then holds no samples, only their
  // summary (target_images->summary), so that the overlap check and the summary read one stream.
  std::optional<TargetImages> target_images;

  const io::StreamSummary& bodySummary() const { return imu ? imu->summary : local.summary; }
};

// `progress`: a progress bar over the images while the target is detected.
LoadedInput loadInput(const CalibrateConfig& config, bool progress);

// Throws io::InputError when the streams cannot overlap for any offset in [min_s, max_s].
void checkOverlap(const LoadedInput& input, double min_s, double max_s);

// Both streams as the engine's measurement log, for obscal::replay (measurement_log.h).
MeasurementLog measurementLog(const LoadedInput& input);

}  // namespace obscal::tools
