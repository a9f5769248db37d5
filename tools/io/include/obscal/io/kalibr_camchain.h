// Reader and writer of Kalibr's camera chain files: camchain.yaml (kalibr_calibrate_cameras) and
// camchain-imucam.yaml (kalibr_calibrate_imu_camera), which OpenVINS and VINS-Fusion read.
//
// Layout (YAML; an OpenCV-style "%YAML:1.0" first line is accepted): one map per camera under the
// keys cam0, cam1, ... (consecutive from cam0; other top-level keys are ignored), Kalibr's keys:
//   camera_model       only 'pinhole' (Kalibr's omni, eucm, ds, ... are named as unsupported)
//   intrinsics         [fu, fv, pu, pv]   (pixels; the principal point must lie in the image)
//   distortion_model   radtan | equidistant | none (pinhole_camera.h)
//   distortion_coeffs  radtan: 4 or 5; equidistant: 4; none: 0 (may then be absent)
//   resolution         [width, height]    (pixels, integers in [1, kMaxImageSide])
//   T_cam_imu          optional, 4 rows of 4: maps points in the IMU frame to the camera frame
//   T_imu_cam          optional, its inverse (OpenVINS' files carry this one); both given: they must
//                      agree within kRigidTransformTolerance
//   T_cn_cnm1          optional, cam1 and later: maps points in camera n-1's frame to camera n's
//   timeshift_cam_imu  optional, s: t_imu = t_cam + shift (docs/conventions.md: tau_bc, cam = c)
//   rostopic           optional, a topic name
//   cam_overlaps       optional, indices of the other cameras of the chain
// Transforms must be rigid: max |C^T C - I| and |bottom row - [0 0 0 1]| within
// kRigidTransformTolerance (the files carry 8 to 17 digits; 4-digit matrices pass), det C > 0;
// the rotation is then projected onto SO(3) (core/se3.h).
//
// Contract: any violation, a file that is missing, unreadable, a directory, not YAML, not a map or
// without a cam0 entry throws InputError naming the file, the line (from 1, where YAML gives one)
// and the key ("cam1.intrinsics"). Never any other exception.
//
// writeKalibrCamchainImucam writes Kalibr's camchain-imucam layout with Kalibr's key names and
// order, in the YAML subset that PyYAML (Kalibr), yaml-cpp and OpenCV's FileStorage (OpenVINS,
// VINS-Fusion) all read: a "%YAML 1.1" directive first (FileStorage refuses a file without one)
// and matrix rows indented below their key (FileStorage refuses them at the key's indentation, as
// PyYAML writes them). Per camera: T_cam_imu (4 rows of 4, when known), T_cn_cnm1 (cam1 and later, from the two
// T_cam_imu, or as given), cam_overlaps, camera_model, distortion_coeffs, distortion_model,
// intrinsics, resolution, rostopic (when known), timeshift_cam_imu (when known). Every number is
// the shortest decimal that reads back to the same double, atomically (atomic_file.h). The reader
// gives back the same PinholeCamera, resolution and timeshift exactly, and the transforms to
// rounding (the projection onto SO(3)). Throws InvalidArgument for cameras not named cam0, cam1,
// ... in order or a rostopic with control characters; obscal::Error if the file cannot be written.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "obscal/core/se3.h"
#include "obscal/models/pinhole_camera.h"

namespace obscal::io {

constexpr double kRigidTransformTolerance = 1e-3;
constexpr int kMaxImageSide = 100000;

struct KalibrCamera {
  KalibrCamera(std::string name_, PinholeCamera camera_, int width_, int height_)
      : name(std::move(name_)), camera(std::move(camera_)), width(width_), height(height_) {}

  std::string name;  // "cam0", "cam1", ...
  PinholeCamera camera;
  int width = 0;   // resolution, pixels
  int height = 0;
  std::optional<SE3> T_cam_imu;      // camera <- IMU
  std::optional<SE3> T_cn_cnm1;      // this camera <- the previous one (cam1 and later)
  std::optional<double> timeshift_cam_imu_s;  // t_imu = t_cam + shift
  std::optional<std::string> rostopic;
  std::vector<int> cam_overlaps;
};

std::vector<KalibrCamera> readKalibrCamchain(const std::string& path);
// The same from text already read; `source` names it in errors.
std::vector<KalibrCamera> parseKalibrCamchain(const std::string& text, const std::string& source);

// The file's text for `cameras`, and the atomic writer of it.
// The entry of a camera <-> IMU calibration's result, which OpenVINS and VINS-Fusion read: `input`
// with its intrinsics, distortion and resolution unchanged, named cam0 (the file holds this one
// camera; Kalibr's writer requires cam0 first), T_cam_imu = T_imu_cam^-1, timeshift_cam_imu as given
// (t_imu = t_cam + shift), the images' topic; T_cn_cnm1 and cam_overlaps, which relate it to
// cameras not in the file, dropped.
KalibrCamera calibratedImucamCamera(const KalibrCamera& input, const SE3& T_imu_cam, double timeshift_cam_imu_s,
                                    const std::string& rostopic);

std::string kalibrCamchainImucamText(const std::vector<KalibrCamera>& cameras);
void writeKalibrCamchainImucam(const std::string& path, const std::vector<KalibrCamera>& cameras);

}  // namespace obscal::io
