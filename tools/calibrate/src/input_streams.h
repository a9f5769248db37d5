// Loading obscal_calibrate's two streams from files or a bag, with what was read and rejected.
//
// Errors: io::InputError naming the file, topic or line (from the readers), and for streams that
// cannot be calibrated against each other: an empty stream, or streams whose time spans do not
// overlap even at the ends of the time-offset search range (both spans are printed).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "calibrate_config.h"
#include "obscal/core/trajectory.h"
#include "obscal/io/pose_files.h"
#include "obscal/models/global_pose.h"

namespace obscal::tools {

struct StreamSummary {
  std::string role;    // "local" or "global"
  std::string source;  // file, or "bag [topic]"
  io::ReadReport report;
  std::size_t skipped_no_fix = 0;  // NavSatFix without a valid fix
  Timestamp first_ns = 0;
  Timestamp last_ns = 0;
};

struct LoadedInput {
  std::vector<StampedPose> local;
  bool position_sensor = false;
  std::vector<StampedPose> global_poses;                 // T_ac
  std::vector<std::optional<Matrix6d>> global_pose_covariances;
  std::vector<StampedPosition> global_positions;        // r_ca_a
  std::vector<std::optional<Eigen::Matrix3d>> global_position_covariances;
  StreamSummary local_summary;
  StreamSummary global_summary;
  std::string enu_origin;  // "lat lon alt" of the ENU frame for NavSatFix input, else empty
};

LoadedInput loadInput(const CalibrateConfig& config);

// Throws io::InputError when the streams cannot overlap for any offset in [min_s, max_s].
void checkOverlap(const LoadedInput& input, double min_s, double max_s);

}  // namespace obscal::tools
