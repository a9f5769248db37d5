// Loading one pose, position or IMU stream for a tool, from a trajectory file, a position file, an
// IMU file or a topic of a ROS 1 bag: the one input layer of obscal_calibrate and obscal_degeneracy.
//
// Sources: a pose file (TUM, EuRoC CSV, hand-eye CSV; pose_files.h), a position file
// (pose_files.h), or a bag topic (bag_reader.h). A bag topic of a position type
// (sensor_msgs/NavSatFix, geometry_msgs/PointStamped) is read as positions when the request accepts
// positions, otherwise it is refused as a pose topic of an unsupported type.
// Validation, messages and counts are the readers': every invalid line or message throws
// InputError naming the file or "bag [topic]" and the line, or with ReadOptions::skip_invalid_lines
// is skipped and counted in StreamSummary::report.
//
// IMU streams (loadImuStream): a EuRoC IMU CSV file (imu_files.h) or a bag topic of sensor_msgs/Imu
// (bag_reader.h readBagImu), with the same validation, counts and errors. The messages' covariances
// are not read: IMU noise is a property of the sensor (kalibr_imu_config.h or options).
//
// Errors: io::InputError from the readers; InputError "the <role> stream has no usable samples" for
// a stream left empty; InvalidArgument when a bag is requested from a build without ROS (the
// message names the CMake switch OBSCAL_WITH_ROS).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "obscal/core/time.h"
#include "obscal/core/trajectory.h"
#include "obscal/io/imu_files.h"
#include "obscal/io/pose_files.h"
#include "obscal/models/global_pose.h"  // Matrix6d

namespace obscal::io {

// Where one stream comes from: `file` or `bag` with `topic`, exactly one of them.
struct StreamRequest {
  std::string role;             // "local", "global", "pose": names the stream in summaries and errors
  std::string file;             // a pose file, or with `file_holds_positions` a position file
  std::string format = "auto";  // pose-file format: auto | tum | euroc | hand-eye (pose_files.h)
  bool file_holds_positions = false;
  std::string bag;
  std::string topic;
  std::string parent_frame;  // for tf2_msgs/TFMessage topics
  std::string child_frame;
  bool accept_positions = false;  // a bag topic may carry positions
  ReadOptions read;               // skip_invalid_lines: --skip-invalid
  bool use_record_time = false;   // bag topics: the bag's record time instead of header stamps
};

// The requests of the three sources (read options left at their defaults).
StreamRequest poseFileRequest(const std::string& role, const std::string& path, const std::string& format);
StreamRequest positionFileRequest(const std::string& role, const std::string& path);
StreamRequest bagTopicRequest(const std::string& role, const std::string& bag, const std::string& topic,
                              const std::string& parent_frame, const std::string& child_frame);

// What was read and rejected, for the tools' summaries and result documents.
struct StreamSummary {
  std::string role;
  std::string source;  // the file, or "bag [topic]"
  ReadReport report;
  std::size_t skipped_no_fix = 0;  // NavSatFix without a valid fix
  Timestamp first_ns = 0;
  Timestamp last_ns = 0;
};

// A loaded stream: poses or positions (never both, never empty), with the covariance each sample
// carried (nullopt: none usable; files carry none).
struct LoadedStream {
  std::vector<StampedPose> poses;  // T_ab
  std::vector<std::optional<Matrix6d>> pose_covariances;
  std::vector<StampedPosition> positions;  // r_ca_a
  std::vector<std::optional<Eigen::Matrix3d>> position_covariances;
  StreamSummary summary;
  std::string enu_origin;  // "lat lon alt" of the ENU frame for NavSatFix input, else empty

  bool holdsPositions() const { return !positions.empty(); }
};

LoadedStream loadStream(const StreamRequest& request);

// Where an IMU stream comes from: `file` (EuRoC IMU CSV) or `bag` with `topic`, exactly one of them
// (otherwise InvalidArgument).
struct ImuStreamRequest {
  std::string file;
  std::string bag;
  std::string topic;
  ReadOptions read;              // skip_invalid_lines: --skip-invalid
  bool use_record_time = false;  // bag topics: the bag's record time instead of header stamps
};

ImuStreamRequest imuFileRequest(const std::string& path);
ImuStreamRequest imuBagTopicRequest(const std::string& bag, const std::string& topic);

// A loaded IMU stream: readings sorted by stamp, never empty; summary.role is "imu".
struct LoadedImuStream {
  std::vector<ImuReading> readings;
  StreamSummary summary;
};

LoadedImuStream loadImuStream(const ImuStreamRequest& request);

}  // namespace obscal::io
