#include "target_images.h"

#include <filesystem>
#include <optional>
#include <utility>

#include "obscal/io/input_error.h"
#include "obscal/io/kalibr_target_config.h"
#include "obscal/vision/detection_cache.h"
#include "obscal/vision/target_detector.h"
#include "progress_bar.h"

namespace obscal::tools {
namespace {

io::KalibrCamera camchainEntry(const std::string& camchain_file, const std::string& name) {
  std::vector<io::KalibrCamera> cameras = io::readKalibrCamchain(camchain_file);
  std::string present;
  for (io::KalibrCamera& camera : cameras) {
    if (camera.name == name) return std::move(camera);
    present += (present.empty() ? "" : ", ") + camera.name;
  }
  throw io::InputError(camchain_file, 0, "has no camera '" + name + "' (--camera); it holds " + present);
}

std::string sizeText(int width, int height) { return std::to_string(width) + " x " + std::to_string(height); }

// The intrinsics hold for the camchain's resolution only.
void checkResolution(const io::KalibrCamera& camera, const std::string& camchain_file, const io::ImageFrame& frame) {
  if (frame.image.cols == camera.width && frame.image.rows == camera.height) return;
  throw io::InputError(camchain_file, 0,
                       camera.name + ".resolution is " + sizeText(camera.width, camera.height) + ", but " +
                           frame.source + " is " + sizeText(frame.image.cols, frame.image.rows) +
                           ": the intrinsics are for another resolution");
}

std::string rostopicOf(const io::ImageSourceRequest& images) {
  std::error_code error;
  if (!std::filesystem::is_directory(images.path, error)) return images.topic;
  return "/" + io::imageFolderCamera(images.topic) + "/image_raw";
}

std::vector<CornerObservation> cornersOf(const vision::TargetDetection& detection) {
  std::vector<CornerObservation> corners(detection.corner_ids.size());
  for (std::size_t k = 0; k < corners.size(); ++k) corners[k] = {detection.corner_ids[k], detection.corner_pixels[k]};
  return corners;
}

}  // namespace

TargetImages detectTargetImages(const TargetImagesRequest& request) {
  TargetImages out(camchainEntry(request.camchain_file, request.camera_name),
                   io::readKalibrTargetConfig(request.target_file));
  out.rostopic = rostopicOf(request.images);
  out.cache_path = request.cache_path;
  const std::unique_ptr<io::ImageSource> source = io::openImageSource(request.images);
  vision::TargetDetector detector(out.target);
  vision::DetectionCache cache(request.cache_path, detector.fingerprint());
  out.cache_note = cache.note();

  io::StreamSummary& summary = out.summary;
  summary.role = "camera";
  summary.source = source->description();
  summary.report.source = summary.source;
  summary.report.format = std::string("images of an ") + kalibrName(out.target.kind());
  {
    ProgressBar progress(source->frameCount(), request.progress, "detecting");
    while (std::optional<io::ImageFrame> frame = source->next()) {
      checkResolution(out.camera, request.camchain_file, *frame);
      const vision::TargetDetection detection = vision::detectCached(detector, cache, frame->image);
      out.detections.add(detection);
      if (summary.report.data_lines++ == 0) summary.first_ns = frame->t_ns;
      summary.last_ns = frame->t_ns;
      if (detection.accepted()) out.images.push_back({frame->t_ns, cornersOf(detection)});
      progress.update(summary.report.data_lines);
    }
  }
  summary.report.accepted = out.images.size();
  out.cache_hits = cache.hits();
  cache.save();

  if (out.images.empty()) {
    std::string message = "no image shows the target of " + request.target_file + ": " + out.detections.text();
    if (out.detections.tagsOutsideGrid() > 0) {
      message += " (the images show tags that are not in this target's grid: does --target describe the printed target?)";
    }
    throw io::InputError(summary.source, 0, message);
  }
  return out;
}

}  // namespace obscal::tools
