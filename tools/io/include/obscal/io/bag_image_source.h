// Images from a topic of a ROS 1 bag: sensor_msgs/Image (the encodings of image_decoding.h) or
// sensor_msgs/CompressedImage (cv::imdecode), streamed one message at a time. ROS adapter: ROS
// headers stay in the source file.
//
// Contract (ImageSource, image_source.h)
//   The constructor validates and opens the bag (bag_validation.h) and checks the topic: a topic
//   that is absent (the message lists the topics present), of another type (lists the supported
//   ones) or empty throws InputError. frameCount() is the topic's message count from the bag's
//   index. Stamps are the header stamps, or the bag's record times with use_record_time.
//   next() reads and decodes one message; a message with an unsupported encoding, a buffer of the
//   wrong size, undecodable compressed data, or a stamp not after the previous frame's (messages
//   are read in the bag's record order) throws InputError naming the bag, the topic and the
//   message index (from 1), and the encoding or both messages' stamps.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>

#include "obscal/io/image_source.h"

namespace obscal::io {

class BagImageSource : public ImageSource {
 public:
  BagImageSource(const std::string& bag_path, const std::string& topic, bool use_record_time = false);
  ~BagImageSource() override;
  BagImageSource(const BagImageSource&) = delete;
  BagImageSource& operator=(const BagImageSource&) = delete;

  std::size_t frameCount() const override;
  std::optional<ImageFrame> next() override;
  const std::string& description() const override;

 private:
  struct Reader;  // the rosbag objects
  std::unique_ptr<Reader> reader_;
};

}  // namespace obscal::io
