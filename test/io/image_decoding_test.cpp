// Decoding sensor_msgs/Image buffers and compressed images to 8-bit gray: every supported encoding
// gives the gray of the same colour image, 16-bit keeps the high byte in either byte order, row
// padding is honoured, and every malformed buffer is refused naming the source and the reason.
#include "obscal/io/image_decoding.h"

#include <cstring>
#include <random>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "reader_test_helpers.h"

namespace obscal::io {
namespace {

using test::inputErrorOf;

cv::Mat randomBgr(int rows, int cols, unsigned seed) {
  cv::Mat bgr(rows, cols, CV_8UC3);
  cv::theRNG().state = seed;
  cv::randu(bgr, 0, 256);
  return bgr;
}

// The image's rows, each padded to `step` bytes, as a message's data field holds them.
std::vector<std::uint8_t> packed(const cv::Mat& image, std::size_t step) {
  std::vector<std::uint8_t> data(step * static_cast<std::size_t>(image.rows), 0xAB);
  const std::size_t row_bytes = static_cast<std::size_t>(image.cols) * image.elemSize();
  for (int r = 0; r < image.rows; ++r) std::memcpy(data.data() + step * static_cast<std::size_t>(r), image.ptr(r), row_bytes);
  return data;
}

RawImageView viewOf(const std::string& encoding, const cv::Mat& image, const std::vector<std::uint8_t>& data,
                    std::size_t step, bool big_endian = false) {
  return {encoding, static_cast<std::uint32_t>(image.cols), static_cast<std::uint32_t>(image.rows),
          static_cast<std::uint32_t>(step), big_endian, data.data(), data.size()};
}

bool sameImage(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::countNonZero(a != b) == 0;
}

TEST(ImageDecodingTest, EveryColourEncodingGivesTheSameGray) {
  const cv::Mat bgr = randomBgr(7, 13, 14);
  cv::Mat expected;
  cv::cvtColor(bgr, expected, cv::COLOR_BGR2GRAY);
  cv::Mat rgb, bgra, rgba;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  cv::cvtColor(bgr, bgra, cv::COLOR_BGR2BGRA);
  cv::cvtColor(bgr, rgba, cv::COLOR_BGR2RGBA);
  for (const auto& [encoding, image] : {std::pair<std::string, cv::Mat>{"bgr8", bgr}, {"rgb8", rgb}, {"bgra8", bgra},
                                        {"rgba8", rgba}, {"mono8", expected}, {"8UC1", expected}}) {
    // With rows padded to a step longer than the pixels, as drivers align them.
    const std::size_t step = static_cast<std::size_t>(image.cols) * image.elemSize() + 3;
    const std::vector<std::uint8_t> data = packed(image, step);
    const cv::Mat gray = grayFromRawImage(viewOf(encoding, image, data, step), "m");
    EXPECT_TRUE(sameImage(gray, expected)) << encoding;
  }
}

TEST(ImageDecodingTest, SixteenBitKeepsTheHighByteInEitherByteOrder) {
  cv::Mat mono16(5, 9, CV_16UC1);
  cv::theRNG().state = 3;
  cv::randu(mono16, 0, 65536);
  cv::Mat expected(mono16.size(), CV_8UC1);
  for (int r = 0; r < mono16.rows; ++r) {
    for (int c = 0; c < mono16.cols; ++c) expected.at<std::uint8_t>(r, c) = static_cast<std::uint8_t>(mono16.at<std::uint16_t>(r, c) >> 8);
  }
  const std::size_t step = 2 * 9;
  const std::vector<std::uint8_t> little = packed(mono16, step);  // the host's order (x86, ARM)
  std::vector<std::uint8_t> big = little;
  for (std::size_t k = 0; k + 1 < big.size(); k += 2) std::swap(big[k], big[k + 1]);
  EXPECT_TRUE(sameImage(grayFromRawImage(viewOf("mono16", mono16, little, step, false), "m"), expected));
  EXPECT_TRUE(sameImage(grayFromRawImage(viewOf("16UC1", mono16, big, step, true), "m"), expected));
}

TEST(ImageDecodingTest, TheFrameOwnsItsPixels) {
  const cv::Mat gray = randomBgr(4, 4, 1).reshape(1, 4).colRange(0, 4).clone();
  std::vector<std::uint8_t> data = packed(gray, 4);
  const cv::Mat decoded = grayFromRawImage(viewOf("mono8", gray, data, 4), "m");
  std::fill(data.begin(), data.end(), 0);  // the message is gone: the frame must not change
  EXPECT_TRUE(sameImage(decoded, gray));
}

TEST(ImageDecodingTest, RefusesMalformedBuffersNamingTheReason) {
  const cv::Mat bgr = randomBgr(4, 6, 2);
  const std::vector<std::uint8_t> data = packed(bgr, 18);
  EXPECT_NE(inputErrorOf([&] { grayFromRawImage(viewOf("bayer_rggb8", bgr, data, 18), "bag [/cam0] message 3"); })
                .find("bag [/cam0] message 3: image encoding 'bayer_rggb8' is not supported (supported: mono8, 8UC1, "
                      "mono16, 16UC1, bgr8, rgb8, bgra8, rgba8)"),
            std::string::npos);
  EXPECT_NE(inputErrorOf([&] { grayFromRawImage(viewOf("bgr8", bgr, data, 17), "m"); }).find("m: the row step 17 is shorter"),
            std::string::npos);
  RawImageView short_data = viewOf("bgr8", bgr, data, 18);
  short_data.size -= 1;
  EXPECT_NE(inputErrorOf([&] { grayFromRawImage(short_data, "m"); }).find("the image data has 71 bytes, expected step x height = 72"),
            std::string::npos);
  RawImageView empty = viewOf("mono8", bgr, data, 18);
  empty.width = 0;
  EXPECT_NE(inputErrorOf([&] { grayFromRawImage(empty, "m"); }).find("the image is empty"), std::string::npos);
  // A step x height that overflows 32 bits must not wrap around to the data's size.
  RawImageView huge = viewOf("mono8", bgr, data, 18);
  huge.step = 1u << 31;
  huge.height = 2;
  huge.width = 8;
  EXPECT_NE(inputErrorOf([&] { grayFromRawImage(huge, "m"); }).find("expected step x height = 4294967296"), std::string::npos);
}

TEST(ImageDecodingTest, DecodesCompressedImagesAndRefusesGarbage) {
  const cv::Mat bgr = randomBgr(8, 10, 5);
  std::vector<std::uint8_t> png;
  ASSERT_TRUE(cv::imencode(".png", bgr, png));
  const cv::Mat gray = grayFromEncodedImage(png.data(), png.size(), "m");
  ASSERT_EQ(gray.type(), CV_8UC1);
  ASSERT_EQ(gray.size(), bgr.size());
  // The codec's own gray conversion: within a grey level of cvtColor's.
  cv::Mat expected, difference;
  cv::cvtColor(bgr, expected, cv::COLOR_BGR2GRAY);
  cv::absdiff(gray, expected, difference);
  double largest = 0.0;
  cv::minMaxLoc(difference, nullptr, &largest);
  EXPECT_LE(largest, 1.0);
  png.resize(png.size() / 2);
  EXPECT_NE(inputErrorOf([&] { grayFromEncodedImage(png.data(), png.size(), "bag [/c] message 2"); })
                .find("bag [/c] message 2: the compressed image cannot be decoded"),
            std::string::npos);
  const std::uint8_t text[] = {'h', 'e', 'l', 'l', 'o'};
  EXPECT_NE(inputErrorOf([&] { grayFromEncodedImage(text, sizeof(text), "m"); }).find("cannot be decoded"), std::string::npos);
  EXPECT_NE(inputErrorOf([&] { grayFromEncodedImage(text, 0, "m"); }).find("the compressed image is empty"), std::string::npos);
}

}  // namespace
}  // namespace obscal::io
