// libFuzzer target: the ROS bag reader (obscal/io/bag_reader.h) behind its structure validation
// (obscal/io/bag_validation.h). The property: every file is read or refused with InputError;
// librosbag is never handed a file that makes it crash or read out of bounds (AddressSanitizer).
#include <cstddef>
#include <cstdint>

#include "fuzz_input_file.h"
#include "obscal/io/bag_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace obscal::io;
  const std::string path = obscal::fuzz::writeInputFile(data, size, ".bag");
  BagReadOptions options;
  options.read.skip_invalid_lines = true;
  try {
    listBagTopics(path);
  } catch (const obscal::InvalidArgument&) {
    return 0;
  }
  for (const char* topic : {"/odom", "/global/pose"}) {
    try {
      readBagPoses(path, topic, options);
    } catch (const obscal::InvalidArgument&) {
    }
  }
  try {
    readBagPositions(path, "/gps/fix", options);
  } catch (const obscal::InvalidArgument&) {
  }
  try {
    readBagImu(path, "/imu", options);
  } catch (const obscal::InvalidArgument&) {
  }
  return 0;
}
