// A camera-IMU recording (camera_imu_scenario.h) as a folder in Kalibr's bagcreater layout, the
// layout io/image_folder_source.h reads:
//   <dir>/cam0/<t_c_ns>.png   every frame, 8-bit grey PNG, named by its c-time stamp
//   <dir>/imu0.csv            the IMU samples, body time (imu_csv_writer.h)
//   <dir>/camchain.yaml, target.yaml, imu.yaml, truth.yaml   (camera_imu_files.h)
//
// Contract: frames are rendered and written one at a time (progress(done, total) after each, when
// given). The whole folder is written to a temporary sibling (<dir>.partial-<pid>) and renamed to
// <dir> at the end, so <dir> is complete or absent: on any failure the temporary is removed and
// the error propagates. <dir> must not exist, or be an empty directory (InvalidArgument otherwise,
// before anything is rendered); obscal::Error when a file cannot be written.
#pragma once

#include <cstddef>
#include <functional>
#include <string>

#include "obscal/simulation/camera_imu_files.h"
#include "obscal/simulation/camera_imu_scenario.h"

namespace obscal {
namespace simulation {

using ProgressCallback = std::function<void(std::size_t done, std::size_t total)>;

void writeCameraImuFolder(const std::string& directory, const CameraImuRecording& recording,
                          const CameraImuTopics& topics = {}, const ProgressCallback& progress = {});

}  // namespace simulation
}  // namespace obscal
