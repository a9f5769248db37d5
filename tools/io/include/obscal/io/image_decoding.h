// Decoding camera images to 8-bit gray, as ROS' sensor_msgs/Image and CompressedImage carry them,
// for the bag image source and the ROS node alike (ROS-free: the caller passes the fields), so an
// image means the same in a bag, on a live topic and, for the encoded formats, in a folder.
//
// Raw images (sensor_msgs/Image): encodings mono8 (and its alias 8UC1), mono16 (16UC1), bgr8,
// rgb8, bgra8, rgba8. Colour is converted with cv::cvtColor (ITU-R BT.601 weights); 16-bit gray
// keeps the high byte (value / 256, Kalibr's conversion and what cv::imread does to a 16-bit PNG
// read as gray), in the byte order `big_endian` says. The buffer must hold `height` rows of `step`
// bytes, a row at least width x pixel size. Encoded images (sensor_msgs/CompressedImage: png, jpeg,
// ...) are decoded with cv::imdecode as gray.
//
// Contract: the result is a CV_8UC1 image that owns its pixels; anything else (an unsupported
// encoding, a buffer of the wrong size, zero width or height, undecodable data) throws InputError
// naming `source` (the bag, topic and message) and the reason. Never any other exception.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

namespace obscal::io {

struct RawImageView {
  std::string encoding;
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::uint32_t step = 0;  // bytes per row
  bool big_endian = false;
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;  // bytes at data
};

// The raw encodings grayFromRawImage accepts, for messages that list them.
const std::vector<std::string>& supportedRawImageEncodings();

cv::Mat grayFromRawImage(const RawImageView& raw, const std::string& source);
cv::Mat grayFromEncodedImage(const std::uint8_t* data, std::size_t size, const std::string& source);

}  // namespace obscal::io
