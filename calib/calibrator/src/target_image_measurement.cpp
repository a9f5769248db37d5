#include "target_image_measurement.h"

#include "obscal/core/errors.h"
#include "obscal/initialization/target_pose.h"

namespace obscal::detail {

std::optional<GlobalMeasurement> targetImageMeasurement(Timestamp t_c_ns, const std::vector<CornerObservation>& corners,
                                                        const TargetCamera& setup, std::string* refusal) {
  TargetPoseOptions pose_options;
  pose_options.pixel_sigma_px = setup.pixel_sigma_px;
  TargetPose pose;
  try {
    pose = estimateTargetPose(corners, setup.target, setup.camera, pose_options);
  } catch (const Error& e) {  // an unknown or repeated corner id, a non-finite pixel
    *refusal = std::string("target image: ") + e.what();
    return std::nullopt;
  }
  if (!pose.ok) {
    *refusal = "target image: no camera pose from its " + std::to_string(corners.size()) + " corners (" + pose.reason + ")";
    return std::nullopt;
  }
  return GlobalMeasurement{t_c_ns, pose.T_tc, Eigen::Vector3d::Zero(), Eigen::MatrixXd(), corners};
}

}  // namespace obscal::detail
