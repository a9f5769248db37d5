// The camera side of a camera <-> IMU calibration (obscal_calibrate --images): the camera's intrinsics
// from a Kalibr camchain, the target from its file, and the corners of the target in every image,
// detected once (a detection cache, vision/detection_cache.h, keeps them for a rerun) and streamed:
// one decoded image in memory at a time.
//
// Contract
//   detectTargetImages reads the camchain entry `camera_name` and the target file first, then every
//   image of the source in stamp order. The images kept are those with an accepted detection, with
//   their corners (ids ascending) and the camera-clock stamp. The cache is saved (atomically) once
//   every image was seen, also when none shows the target, so that a rerun detects nothing again.
//   Errors, io::InputError (an InvalidArgument) naming the file:
//   - a camchain without the entry (the entries present are listed);
//   - an image whose size is not the camchain's resolution: intrinsics for another resolution
//     (both sizes, the camchain file and the image);
//   - no image with the target: the image input, the detection counts and, when tags of another
//     grid were decoded, a hint that the target file does not describe the printed target;
//   and those of the readers (kalibr_camchain.h, kalibr_target_config.h, image_input.h).
//   The detector's and cache's own errors (obscal::Error when the cache cannot be written) pass.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "obscal/core/time.h"
#include "obscal/io/image_input.h"
#include "obscal/io/kalibr_camchain.h"
#include "obscal/io/stream_input.h"
#include "obscal/models/calibration_target.h"
#include "obscal/models/corner_observation.h"
#include "obscal/vision/detection_summary.h"

namespace obscal::tools {

struct TargetImagesRequest {
  io::ImageSourceRequest images;
  std::string target_file;
  std::string camchain_file;
  std::string camera_name = "cam0";
  std::string cache_path;
  bool progress = false;  // a progress bar on stderr
};

// One image with the target: its corners, stamped in the camera's clock.
struct TargetImageCorners {
  Timestamp t_c_ns = 0;
  std::vector<CornerObservation> corners;
};

struct TargetImages {
  TargetImages(io::KalibrCamera camera_, CalibrationTarget target_)
      : camera(std::move(camera_)), target(std::move(target_)) {}

  io::KalibrCamera camera;  // the camchain entry as read: the intrinsics pass through unchanged
  CalibrationTarget target;
  std::vector<TargetImageCorners> images;  // the images with the target, stamp order
  vision::DetectionSummary detections;     // every image: counts and rejections
  // The camera as a stream: role "camera", the image source, data_lines every image, accepted those
  // with the target, the span of every image's stamp.
  io::StreamSummary summary;
  std::string rostopic;  // the image topic as a camchain names it (a folder: kalibr_bagcreater's /camN/image_raw)
  std::string cache_path;
  std::string cache_note;  // why an existing cache file was not used, or empty
  int cache_hits = 0;      // images whose detection came from the cache
};

TargetImages detectTargetImages(const TargetImagesRequest& request);

}  // namespace obscal::tools
