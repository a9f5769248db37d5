#include "obscal/io/image_input.h"

#include <filesystem>

#include "obscal/core/errors.h"
#include "obscal/io/image_folder_source.h"
#include "obscal/io/input_error.h"
#ifdef OBSCAL_WITH_ROS
#include "obscal/io/bag_image_source.h"
#endif

namespace obscal::io {

std::string imageFolderCamera(const std::string& topic) {
  if (topic.empty()) return "cam0";
  // kalibr_bagcreater publishes the folder camN as /camN/image_raw.
  const std::string prefix = "/", suffix = "/image_raw";
  if (topic.size() > prefix.size() + suffix.size() && topic.compare(0, 1, prefix) == 0 &&
      topic.compare(topic.size() - suffix.size(), suffix.size(), suffix) == 0) {
    return topic.substr(1, topic.size() - 1 - suffix.size());
  }
  return topic;
}

std::unique_ptr<ImageSource> openImageSource(const ImageSourceRequest& request) {
  std::error_code error;
  if (std::filesystem::is_directory(request.path, error)) {
    return std::make_unique<ImageFolderSource>(request.path, imageFolderCamera(request.topic), request.read);
  }
  if (!std::filesystem::exists(request.path, error)) {
    throw InputError(request.path, 0, "does not exist (expected a ROS 1 bag or a folder in Kalibr's layout)");
  }
  if (request.topic.empty()) throw InputError(request.path, 0, "a bag needs the image topic to read (--image-topic)");
#ifdef OBSCAL_WITH_ROS
  return std::make_unique<BagImageSource>(request.path, request.topic, request.use_record_time);
#else
  throw InvalidArgument("reading images from a bag needs a build with ROS (CMake option OBSCAL_WITH_ROS)");
#endif
}

}  // namespace obscal::io
