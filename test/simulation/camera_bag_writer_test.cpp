// The camera-IMU bag (camera_bag_writer.h) reads back through io::BagImageSource and io::readBagImu
// with the same stamps, pixels and IMU samples.
#include "obscal/simulation/camera_bag_writer.h"

#include <optional>

#include <gtest/gtest.h>

#include "obscal/io/bag_image_source.h"
#include "obscal/io/bag_reader.h"
#include "expect_recorded_frames.h"
#include "test_directory.h"

namespace obscal {
namespace simulation {
namespace {

TEST(CameraBagWriterTest, ReadsBackWithTheSameStampsPixelsAndImu) {
  const TestDirectory directory;
  CameraImuOptions options;
  options.motion.duration_s = 0.5;
  options.camera = scaledCamera(eurocCam0(), 0.5);
  options.render.supersampling = 1;
  options.seed = 4;
  const CameraImuRecording recording = simulateCameraImu(options);
  const std::string bag = directory.file("recording.bag");
  std::size_t frames_written = 0;
  writeCameraImuBag(bag, recording, {}, [&](std::size_t done, std::size_t) { frames_written = done; });
  EXPECT_EQ(frames_written, recording.frameCount());

  io::BagImageSource source(bag, "/cam0/image_raw");
  expectRecordedFrames(source, recording);

  const std::vector<io::ImuReading> imu = io::readBagImu(bag, "/imu0");
  ASSERT_EQ(imu.size(), recording.imu().size());
  for (std::size_t k = 0; k < imu.size(); ++k) {
    EXPECT_EQ(imu[k].t_ns, recording.imu()[k].t_ns);
    EXPECT_EQ(imu[k].gyro, recording.imu()[k].gyro_b);
    EXPECT_EQ(imu[k].accel, recording.imu()[k].accel_b);
  }
  EXPECT_THROW(writeCameraImuBag(directory.file("x.bag"), recording, {"", "/imu0"}), InvalidArgument);
}

}  // namespace
}  // namespace simulation
}  // namespace obscal
