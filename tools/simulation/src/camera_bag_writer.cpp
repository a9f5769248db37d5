#include "obscal/simulation/camera_bag_writer.h"

#include <rosbag/bag.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/image_encodings.h>

#include <cstring>

#include "obscal/core/errors.h"
#include "obscal/io/atomic_file.h"
#include "obscal/io/ros_message_conversion.h"
#include "ros_imu_message.h"

namespace obscal {
namespace simulation {
namespace {

sensor_msgs::Image imageMessage(const CameraFrame& frame) {
  const cv::Mat& image = frame.rendered.image;
  sensor_msgs::Image msg;
  msg.header.stamp = io::rosTime(frame.pose.t_c_ns);
  msg.header.frame_id = "cam0";
  msg.height = static_cast<std::uint32_t>(image.rows);
  msg.width = static_cast<std::uint32_t>(image.cols);
  msg.encoding = sensor_msgs::image_encodings::MONO8;
  msg.is_bigendian = 0;
  msg.step = static_cast<std::uint32_t>(image.cols);
  msg.data.resize(static_cast<std::size_t>(image.rows) * static_cast<std::size_t>(image.cols));
  for (int row = 0; row < image.rows; ++row) {
    std::memcpy(&msg.data[static_cast<std::size_t>(row) * msg.step], image.ptr<std::uint8_t>(row), msg.step);
  }
  return msg;
}

}  // namespace

void writeCameraImuBag(const std::string& path, const CameraImuRecording& recording, const CameraImuTopics& topics,
                       const ProgressCallback& progress) {
  if (topics.image_topic.empty() || topics.imu_topic.empty()) {
    throw InvalidArgument("writeCameraImuBag: the image and IMU topic names must not be empty");
  }
  io::writeFileAtomically(path, [&](const std::string& temporary) {
    rosbag::Bag bag;
    try {
      bag.open(temporary, rosbag::bagmode::Write);
      for (const ImuSample& sample : recording.imu()) {
        const sensor_msgs::Imu msg = detail::imuMessage(sample, recording.options().imu, "imu0");
        bag.write(topics.imu_topic, msg.header.stamp, msg);
      }
      const std::size_t total = recording.frameCount();
      for (std::size_t i = 0; i < total; ++i) {
        const sensor_msgs::Image msg = imageMessage(recording.frame(i));
        bag.write(topics.image_topic, msg.header.stamp, msg);
        if (progress) progress(i + 1, total);
      }
      bag.close();
    } catch (const rosbag::BagException& e) {
      throw Error("cannot write bag '" + path + "': " + e.what());
    }
  });
}

}  // namespace simulation
}  // namespace obscal
