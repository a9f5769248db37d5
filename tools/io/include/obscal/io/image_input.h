// Opening the images a tool reads (`--images BAG_OR_FOLDER --image-topic T`): a folder in Kalibr's
// bagcreater layout (image_folder_source.h) or a topic of a ROS 1 bag (bag_image_source.h).
//
// A folder: `topic` names the camera folder, as "cam1" or as kalibr_bagcreater's topic for it,
// "/cam1/image_raw"; empty means cam0. A file: a bag, `topic` its image topic (required).
// Errors: InputError from the sources (a path that is neither, a missing camera folder or topic,
// ...); InvalidArgument when a bag is given to a build without ROS (the message names the CMake
// switch OBSCAL_WITH_ROS).
#pragma once

#include <memory>
#include <string>

#include "obscal/io/image_source.h"
#include "obscal/io/pose_files.h"

namespace obscal::io {

struct ImageSourceRequest {
  std::string path;   // a folder or a bag
  std::string topic;  // the bag's image topic, or the folder's camera
  ReadOptions read;   // folders: skip_invalid_lines (--skip-invalid) skips files not named <t_ns>.png
  bool use_record_time = false;  // bags: the record time instead of the header stamp
};

std::unique_ptr<ImageSource> openImageSource(const ImageSourceRequest& request);

// The camera folder a topic names in a bagcreater folder: "cam1" and "/cam1/image_raw" -> "cam1",
// "" -> "cam0"; any other topic is returned as given (and then reported missing by the source).
std::string imageFolderCamera(const std::string& topic);

}  // namespace obscal::io
