// A stream of camera images, one decoded frame at a time: the input of target detection.
//
// Contract
//   frameCount() is the number of frames the source holds, known without decoding any (for a
//   progress bar). next() decodes and returns the next frame, or std::nullopt after the last;
//   frames come in strictly increasing stamp order, each an 8-bit single-channel (CV_8UC1) image
//   of its own (no two frames share pixels), so that a caller holds only the frames it keeps:
//   a 60 s recording at 20 Hz of 752x480 images is 430 MB, never all in memory at once.
//   A frame that cannot be read (undecodable, an unsupported encoding, out of stamp order) throws
//   io::InputError naming the file or the bag, topic and message; never another exception.
// Sources: image_folder_source.h (Kalibr's bagcreater folder layout, ROS-free) and
// bag_image_source.h (a ROS 1 bag topic); image_input.h opens either from one path.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include <opencv2/core/mat.hpp>

#include "obscal/core/time.h"

namespace obscal::io {

struct ImageFrame {
  Timestamp t_ns = 0;
  cv::Mat image;       // CV_8UC1
  std::string source;  // names the frame in errors: the file, or "bag [topic] message N"
};

class ImageSource {
 public:
  virtual ~ImageSource() = default;

  virtual std::size_t frameCount() const = 0;
  virtual std::optional<ImageFrame> next() = 0;
  // The folder, or "bag [topic]".
  virtual const std::string& description() const = 0;
};

}  // namespace obscal::io
