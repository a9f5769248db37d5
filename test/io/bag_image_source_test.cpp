// The bag image source on bags written here with rosbag: raw and compressed topics read frame by
// frame with the pixels and stamps written, counted from the index; malformed messages, stamps out
// of order and wrong topics refused naming the bag, the topic and the message.
#include "obscal/io/bag_image_source.h"

#include <filesystem>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <rosbag/bag.h>
#include <sensor_msgs/CompressedImage.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/Imu.h>

#include "obscal/io/image_folder_source.h"
#include "obscal/io/image_input.h"
#include "reader_test_helpers.h"
#include "unique_temp_path.h"

namespace obscal::io {
namespace {

using test::inputErrorOf;

cv::Mat imageFor(int k) {
  cv::Mat image(20, 30, CV_8UC1);
  for (int r = 0; r < image.rows; ++r) {
    for (int c = 0; c < image.cols; ++c) image.at<std::uint8_t>(r, c) = static_cast<std::uint8_t>((37 * k + 5 * r + c) % 256);
  }
  return image;
}

bool sameImage(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::countNonZero(a != b) == 0;
}

ros::Time stampOf(int k) { return ros::Time(1403715273, 0) + ros::Duration(0.05 * k); }

sensor_msgs::Image rawMessage(const cv::Mat& image, const std::string& encoding, ros::Time stamp, bool big_endian = false) {
  sensor_msgs::Image msg;
  msg.header.stamp = stamp;
  msg.encoding = encoding;
  msg.width = static_cast<std::uint32_t>(image.cols);
  msg.height = static_cast<std::uint32_t>(image.rows);
  msg.step = static_cast<std::uint32_t>(image.cols * image.elemSize());
  msg.is_bigendian = big_endian;
  const cv::Mat continuous = image.clone();
  msg.data.assign(continuous.data, continuous.data + continuous.total() * continuous.elemSize());
  if (big_endian) {
    for (std::size_t k = 0; k + 1 < msg.data.size(); k += 2) std::swap(msg.data[k], msg.data[k + 1]);
  }
  return msg;
}

sensor_msgs::CompressedImage compressedMessage(const cv::Mat& image, ros::Time stamp) {
  sensor_msgs::CompressedImage msg;
  msg.header.stamp = stamp;
  msg.format = "mono8; png compressed";
  cv::imencode(".png", image, msg.data);
  return msg;
}

cv::Mat sixteenBit(int k) {
  cv::Mat image;
  imageFor(k).convertTo(image, CV_16UC1, 256.0);
  return image + cv::Scalar(0x5A);  // low bytes that the 8-bit frame drops
}

class BagImageSourceTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    path_ = obscal::test::uniqueTempPath("images.bag");
    rosbag::Bag bag(path_, rosbag::bagmode::Write);
    bag.setChunkThreshold(8192);  // several chunks
    for (int k = 0; k < 6; ++k) {
      bag.write("/cam0/image_raw", stampOf(k), rawMessage(imageFor(k), "mono8", stampOf(k)));
      bag.write("/cam0/image_raw/compressed", stampOf(k), compressedMessage(imageFor(k), stampOf(k)));
      bag.write("/cam0/mono16", stampOf(k), rawMessage(sixteenBit(k), "mono16", stampOf(k), k % 2 == 1));
      cv::Mat bgr;
      cv::cvtColor(imageFor(k), bgr, cv::COLOR_GRAY2BGR);
      bag.write("/cam0/bgr8", stampOf(k), rawMessage(bgr, "bgr8", stampOf(k)));
    }
    bag.write("/cam0/bayer", stampOf(0), rawMessage(imageFor(0), "mono8", stampOf(0)));
    bag.write("/cam0/bayer", stampOf(1), rawMessage(imageFor(1), "mono8", stampOf(1)));
    bag.write("/cam0/bayer", stampOf(2), rawMessage(imageFor(2), "bayer_grbg8", stampOf(2)));
    // Header stamps out of order (recorded in order).
    bag.write("/cam0/disorder", stampOf(0), rawMessage(imageFor(0), "mono8", stampOf(0)));
    bag.write("/cam0/disorder", stampOf(1), rawMessage(imageFor(1), "mono8", stampOf(2)));
    bag.write("/cam0/disorder", stampOf(2), rawMessage(imageFor(2), "mono8", stampOf(1)));
    sensor_msgs::CompressedImage junk = compressedMessage(imageFor(0), stampOf(0));
    junk.data.resize(junk.data.size() / 3);
    bag.write("/cam0/junk/compressed", stampOf(0), junk);
    sensor_msgs::Imu imu;
    imu.header.stamp = stampOf(0);
    imu.orientation.w = 1.0;
    bag.write("/imu0", stampOf(0), imu);
    bag.close();
  }
  static void TearDownTestSuite() { std::filesystem::remove(path_); }

  static std::string path_;
};

std::string BagImageSourceTest::path_;

TEST_F(BagImageSourceTest, ReadsRawAndCompressedTopicsFrameByFrame) {
  for (const std::string topic : {"/cam0/image_raw", "/cam0/image_raw/compressed", "/cam0/bgr8"}) {
    SCOPED_TRACE(topic);
    BagImageSource source(path_, topic);
    EXPECT_EQ(source.frameCount(), 6u);
    EXPECT_EQ(source.description(), path_ + " [" + topic + "]");
    for (int k = 0; k < 6; ++k) {
      const std::optional<ImageFrame> frame = source.next();
      ASSERT_TRUE(frame.has_value());
      EXPECT_EQ(frame->t_ns, static_cast<Timestamp>(stampOf(k).toNSec()));
      EXPECT_TRUE(sameImage(frame->image, imageFor(k)));
      EXPECT_EQ(frame->source, path_ + " [" + topic + "] message " + std::to_string(k + 1));
    }
    EXPECT_FALSE(source.next().has_value());
  }
}

TEST_F(BagImageSourceTest, SixteenBitFramesMatchTheSameImageInAFolder) {
  const std::string dir = obscal::test::uniqueTempPath("mono16_folder");
  std::filesystem::create_directories(dir + "/cam0");
  for (int k = 0; k < 6; ++k) ASSERT_TRUE(cv::imwrite(dir + "/cam0/" + std::to_string(stampOf(k).toNSec()) + ".png", sixteenBit(k)));
  BagImageSource bag(path_, "/cam0/mono16");  // little- and big-endian messages alternate
  ImageFolderSource folder(dir);
  for (int k = 0; k < 6; ++k) {
    const ImageFrame from_bag = *bag.next();
    const ImageFrame from_folder = *folder.next();
    EXPECT_EQ(from_bag.t_ns, from_folder.t_ns);
    EXPECT_TRUE(sameImage(from_bag.image, imageFor(k))) << k;
    EXPECT_TRUE(sameImage(from_bag.image, from_folder.image)) << k;
  }
  std::filesystem::remove_all(dir);
}

TEST_F(BagImageSourceTest, NamesTheMessageThatCannotBeRead) {
  BagImageSource bayer(path_, "/cam0/bayer");
  EXPECT_TRUE(bayer.next().has_value());
  EXPECT_TRUE(bayer.next().has_value());
  EXPECT_NE(inputErrorOf([&] { bayer.next(); })
                .find(path_ + " [/cam0/bayer] message 3: image encoding 'bayer_grbg8' is not supported"),
            std::string::npos);
  BagImageSource disorder(path_, "/cam0/disorder");
  disorder.next();
  disorder.next();
  EXPECT_NE(inputErrorOf([&] { disorder.next(); })
                .find("[/cam0/disorder] message 3: stamp 1403715273050000000 ns is not after the previous message's (2, "
                      "1403715273100000000 ns)"),
            std::string::npos);
  // In record order the same messages are in time order.
  BagImageSource by_record_time(path_, "/cam0/disorder", true);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(by_record_time.next()->t_ns, static_cast<Timestamp>(stampOf(k).toNSec()));
  BagImageSource junk(path_, "/cam0/junk/compressed");
  EXPECT_NE(inputErrorOf([&] { junk.next(); })
                .find("[/cam0/junk/compressed] message 1: the compressed image cannot be decoded"),
            std::string::npos);
}

TEST_F(BagImageSourceTest, RefusesMissingAndWrongTopics) {
  const std::string absent = inputErrorOf([&] { BagImageSource source(path_, "/cam1/image_raw"); });
  EXPECT_NE(absent.find("topic '/cam1/image_raw' is not in the bag; topics present:"), std::string::npos) << absent;
  EXPECT_NE(absent.find("/cam0/image_raw (sensor_msgs/Image, 6 messages)"), std::string::npos) << absent;
  EXPECT_NE(inputErrorOf([&] { BagImageSource source(path_, "/imu0"); })
                .find("topic '/imu0' has type sensor_msgs/Imu, which is not a supported image type (supported: "
                      "sensor_msgs/Image, sensor_msgs/CompressedImage)"),
            std::string::npos);
  EXPECT_NE(inputErrorOf([&] { BagImageSource source("/nonexistent/images.bag", "/cam0/image_raw"); }).find("/nonexistent/images.bag"),
            std::string::npos);
}

TEST_F(BagImageSourceTest, OpensFromOnePath) {
  const std::unique_ptr<ImageSource> source = openImageSource({path_, "/cam0/image_raw/compressed", {}, false});
  EXPECT_EQ(source->frameCount(), 6u);
  EXPECT_TRUE(sameImage(source->next()->image, imageFor(0)));
  EXPECT_NE(inputErrorOf([&] { openImageSource({path_, "", {}, false}); }).find("a bag needs the image topic"), std::string::npos);
}

}  // namespace
}  // namespace obscal::io
