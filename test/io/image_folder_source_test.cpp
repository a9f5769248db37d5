// The Kalibr bagcreater folder source: frames in stamp order with the pixels written, counted
// before any is decoded; names that are not <t_ns>.<image> reported as invalid lines are, duplicate
// stamps refused naming both files, and the IMU file found beside the cameras.
#include "obscal/io/image_folder_source.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "obscal/io/image_input.h"
#include "obscal/io/imu_files.h"
#include "reader_test_helpers.h"
#include "unique_temp_path.h"

namespace obscal::io {
namespace {

namespace fs = std::filesystem;
using test::inputErrorOf;

// A gray image whose pixels encode the stamp, so that a frame shows which file it came from.
cv::Mat imageFor(Timestamp t_ns) {
  cv::Mat image(24, 32, CV_8UC1);
  for (int r = 0; r < image.rows; ++r) {
    for (int c = 0; c < image.cols; ++c) image.at<std::uint8_t>(r, c) = static_cast<std::uint8_t>((t_ns / 1000 + 7 * r + c) % 251);
  }
  return image;
}

bool sameImage(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::countNonZero(a != b) == 0;
}

class ImageFolderSourceTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = obscal::test::uniqueTempPath(::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_ + "/cam0");
  }
  void TearDown() override { fs::remove_all(dir_); }

  void writeImage(const std::string& name, const cv::Mat& image) const { ASSERT_TRUE(cv::imwrite(dir_ + "/cam0/" + name, image)); }
  void writeFile(const std::string& relative, const std::string& text) const {
    std::ofstream(dir_ + "/" + relative, std::ios::binary) << text;
  }

  std::string dir_;
};

// EuRoC-like stamps, listed out of order; one image is a JPEG-free lossless format of another kind.
const Timestamp kStamps[] = {1403715273312143104, 1403715273262142976, 1403715273362142976, 1403715273412143104};

TEST_F(ImageFolderSourceTest, ReadsTheFramesInStampOrderCountedBeforeDecoding) {
  for (const Timestamp t : kStamps) writeImage(std::to_string(t) + (t == kStamps[3] ? ".PGM" : ".png"), imageFor(t));
  writeFile("imu0.csv", "#timestamp [ns],w_RS_S_x [rad s^-1],w_RS_S_y,w_RS_S_z,a_RS_S_x [m s^-2],a_RS_S_y,a_RS_S_z\n"
                        "1403715273262142976,0.01,0.02,0.03,9.8,0.1,0.2\n"
                        "1403715273267142912,0.01,0.02,0.03,9.8,0.1,0.2\n");
  ImageFolderSource source(dir_);
  EXPECT_EQ(source.frameCount(), 4u);
  EXPECT_EQ(source.report().accepted, 4u);
  EXPECT_EQ(source.description(), dir_ + "/cam0");
  std::vector<Timestamp> sorted(std::begin(kStamps), std::end(kStamps));
  std::sort(sorted.begin(), sorted.end());
  for (const Timestamp t : sorted) {
    const std::optional<ImageFrame> frame = source.next();
    ASSERT_TRUE(frame.has_value());
    EXPECT_EQ(frame->t_ns, t);
    EXPECT_TRUE(sameImage(frame->image, imageFor(t))) << frame->source;
    EXPECT_NE(frame->source.find(std::to_string(t)), std::string::npos);
  }
  EXPECT_FALSE(source.next().has_value());
  // The IMU beside the cameras reads with the EuRoC IMU reader.
  ASSERT_EQ(source.imuFile().value_or(""), dir_ + "/imu0.csv");
  EXPECT_EQ(readImuFile(*source.imuFile()).size(), 2u);
}

TEST_F(ImageFolderSourceTest, SixteenBitImagesKeepTheirHighByte) {
  cv::Mat deep(6, 8, CV_16UC1);
  for (int k = 0; k < deep.rows * deep.cols; ++k) deep.at<std::uint16_t>(k / 8, k % 8) = static_cast<std::uint16_t>(1000 * k + 255);
  writeImage("1000.png", deep);
  ImageFolderSource source(dir_);
  const ImageFrame frame = *source.next();
  ASSERT_EQ(frame.image.type(), CV_8UC1);
  for (int k = 0; k < deep.rows * deep.cols; ++k) EXPECT_EQ(frame.image.at<std::uint8_t>(k / 8, k % 8), (1000 * k + 255) >> 8);
  EXPECT_FALSE(source.imuFile().has_value());
}

TEST_F(ImageFolderSourceTest, ReportsEveryNameThatIsNotAStampedImage) {
  writeImage("1000.png", imageFor(1000));
  for (const auto& [name, why] : std::vector<std::pair<std::string, std::string>>{
           {"notes.txt", "file 'notes.txt' has no image extension"},
           {"1001.txt", "file '1001.txt' has no image extension"},
           {"frame_0001.png", "file 'frame_0001.png' is not named by its stamp in integer nanoseconds (<t_ns>.png)"},
           {"1.5e9.png", "file '1.5e9.png' is not named by its stamp"},
           {"-1000.png", "file '-1000.png' is not named by its stamp"},
           {"99999999999999999999.png", "file '99999999999999999999.png' is not named by its stamp"},
           {".DS_Store", "file '.DS_Store' has no image extension"},
           {"1002.png/", "file '1002.png' is not a regular file"},
       }) {
    SCOPED_TRACE(name);
    if (name.back() == '/') {
      fs::create_directories(dir_ + "/cam0/" + name);
    } else {
      writeFile("cam0/" + name, "x");
    }
    EXPECT_NE(inputErrorOf([&] { ImageFolderSource source(dir_); }).find(dir_ + "/cam0: " + why), std::string::npos)
        << inputErrorOf([&] { ImageFolderSource source(dir_); });
    // Skipped and counted on request, within the limit of invalid entries.
    ReadOptions skip;
    skip.skip_invalid_lines = true;
    skip.max_invalid_fraction = 0.6;
    const ImageFolderSource source(dir_, "cam0", skip);
    EXPECT_EQ(source.frameCount(), 1u);
    EXPECT_EQ(source.report().invalid_lines, 1u);
    ASSERT_EQ(source.report().issues.size(), 1u);
    EXPECT_NE(source.report().issues[0].message.find(why), std::string::npos);
    fs::remove_all(dir_ + "/cam0/" + name);
  }
  // Beyond max_invalid_fraction (5 % by default) skipping still refuses: another format, not junk.
  writeFile("cam0/a.txt", "x");
  ReadOptions skip;
  skip.skip_invalid_lines = true;
  EXPECT_NE(inputErrorOf([&] { ImageFolderSource source(dir_, "cam0", skip); })
                .find("1 of 2 files are not images named by their stamp; first: file 'a.txt'"),
            std::string::npos);
}

TEST_F(ImageFolderSourceTest, RefusesDuplicateStampsNamingBothFiles) {
  writeImage("123.png", imageFor(123));
  writeImage("0123.png", imageFor(0));
  writeImage("200.png", imageFor(200));
  EXPECT_NE(inputErrorOf([&] { ImageFolderSource source(dir_); })
                .find(dir_ + "/cam0: files '0123.png' and '123.png' carry the same stamp 123 ns"),
            std::string::npos)
      << inputErrorOf([&] { ImageFolderSource source(dir_); });
  ReadOptions skip;
  skip.skip_invalid_lines = true;
  ImageFolderSource source(dir_, "cam0", skip);
  EXPECT_EQ(source.frameCount(), 2u);
  EXPECT_TRUE(sameImage(source.next()->image, imageFor(0)));  // the first in name order is kept
}

TEST_F(ImageFolderSourceTest, NamesWhatIsMissingOrUnreadable) {
  EXPECT_NE(inputErrorOf([&] { ImageFolderSource source(dir_); }).find(dir_ + "/cam0: holds no image named <t_ns>.png"),
            std::string::npos);
  fs::create_directories(dir_ + "/cam1");
  fs::create_directories(dir_ + "/cam10");
  EXPECT_NE(inputErrorOf([&] { ImageFolderSource source(dir_, "cam2"); })
                .find(dir_ + ": has no camera folder 'cam2' (camera folders present: cam0, cam1, cam10)"),
            std::string::npos);
  EXPECT_NE(inputErrorOf([&] { ImageFolderSource source(dir_ + "/nothing"); }).find("is not a folder"), std::string::npos);
  writeFile("cam0/1000.png", "not a png at all");
  ImageFolderSource source(dir_);
  EXPECT_EQ(source.frameCount(), 1u);
  EXPECT_NE(inputErrorOf([&] { source.next(); }).find(dir_ + "/cam0/1000.png: cannot read the image"), std::string::npos);
}

TEST_F(ImageFolderSourceTest, OpensFromOnePathWithKalibrsTopicNames) {
  fs::create_directories(dir_ + "/cam1");
  ASSERT_TRUE(cv::imwrite(dir_ + "/cam1/5000.png", imageFor(5000)));
  writeImage("4000.png", imageFor(4000));
  EXPECT_EQ(imageFolderCamera(""), "cam0");
  EXPECT_EQ(imageFolderCamera("/cam1/image_raw"), "cam1");
  EXPECT_EQ(imageFolderCamera("cam1"), "cam1");
  for (const auto& [topic, stamp] : {std::pair<std::string, Timestamp>{"", 4000}, {"/cam1/image_raw", 5000}, {"cam1", 5000}}) {
    const std::unique_ptr<ImageSource> source = openImageSource({dir_, topic, {}, false});
    EXPECT_EQ(source->next()->t_ns, stamp) << topic;
  }
  EXPECT_NE(inputErrorOf([&] { openImageSource({dir_ + "/absent", "", {}, false}); }).find("does not exist"), std::string::npos);
  EXPECT_NE(inputErrorOf([&] { openImageSource({dir_ + "/cam0/4000.png", "", {}, false}); })
                .find("a bag needs the image topic to read (--image-topic)"),
            std::string::npos);
}

}  // namespace
}  // namespace obscal::io
