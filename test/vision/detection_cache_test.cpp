// The detection cache: a rerun reads back identical detections without detecting; a corrupt,
// truncated or foreign file is ignored with a note, never trusted. And the per-recording summary.
#include "obscal/vision/detection_cache.h"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "obscal/vision/detection_summary.h"
#include "rendered_views.h"
#include "unique_temp_path.h"

namespace obscal {
namespace {

using vision::DetectionCache;
using vision::TargetDetection;

std::vector<cv::Mat> renderedImages(const CalibrationTarget& target) {
  const simulation::TargetRenderer renderer(target, test::pinholeCamera(), test::kWidth, test::kHeight);
  std::vector<cv::Mat> images;
  for (double tilt : {0.0, 20.0}) {
    images.push_back(renderer.render(test::viewOf(test::cornerCentre(target), 0.6, tilt)).image);
  }
  images.push_back(renderer.render(test::viewOf(Eigen::Vector3d(5.0, 0.0, 0.0), 1.0)).image);  // no target
  return images;
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void writeFile(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

TEST(DetectionCacheTest, SecondRunReadsIdenticalDetectionsWithoutDetecting) {
  const CalibrationTarget grid = CalibrationTarget::aprilGrid({3, 2, 0.088, 0.3});
  const std::vector<cv::Mat> images = renderedImages(grid);
  const std::string path = test::uniqueTempPath("detections.cache");
  std::remove(path.c_str());
  vision::TargetDetector detector(grid);
  std::vector<TargetDetection> first;
  {
    DetectionCache cache(path, detector.fingerprint());
    EXPECT_TRUE(cache.note().empty());
    for (const cv::Mat& image : images) first.push_back(vision::detectCached(detector, cache, image));
    EXPECT_EQ(cache.hits(), 0);
    cache.save();
  }
  DetectionCache cache(path, detector.fingerprint());
  EXPECT_TRUE(cache.note().empty()) << cache.note();
  ASSERT_EQ(cache.size(), images.size());
  for (std::size_t i = 0; i < images.size(); ++i) {
    const TargetDetection again = vision::detectCached(detector, cache, images[i]);
    EXPECT_EQ(again.rejection, first[i].rejection);
    EXPECT_EQ(again.corner_ids, first[i].corner_ids);
    ASSERT_EQ(again.corner_pixels.size(), first[i].corner_pixels.size());
    for (std::size_t k = 0; k < again.corner_pixels.size(); ++k) {
      EXPECT_EQ(again.corner_pixels[k], first[i].corner_pixels[k]);  // bit for bit
    }
  }
  EXPECT_EQ(cache.hits(), static_cast<int>(images.size()));
  EXPECT_TRUE(first[0].accepted());
  EXPECT_EQ(first[2].rejection, vision::RejectionReason::kNoTarget);
  std::remove(path.c_str());
}

TEST(DetectionCacheTest, CorruptTruncatedOrForeignFilesAreIgnoredWithANote) {
  const CalibrationTarget grid = CalibrationTarget::aprilGrid({3, 2, 0.088, 0.3});
  const std::vector<cv::Mat> images = renderedImages(grid);
  const std::string path = test::uniqueTempPath("corrupt.cache");
  vision::TargetDetector detector(grid);
  {
    DetectionCache cache(path, detector.fingerprint());
    for (const cv::Mat& image : images) vision::detectCached(detector, cache, image);
    cache.save();
  }
  const std::string good = readFile(path);
  auto expectIgnored = [&](const std::string& text, const std::string& fingerprint, const std::string& why) {
    writeFile(path, text);
    DetectionCache cache(path, fingerprint);
    EXPECT_EQ(cache.size(), 0u) << why;
    EXPECT_NE(cache.note().find(path), std::string::npos) << why << ": " << cache.note();
    EXPECT_NE(cache.note().find("ignored"), std::string::npos) << why << ": " << cache.note();
  };
  expectIgnored(good.substr(0, good.size() / 2), detector.fingerprint(), "truncated");
  std::string flipped = good;
  flipped[flipped.find("corner ") + 9] ^= 1;  // one digit of a corner id or pixel changed
  expectIgnored(flipped, detector.fingerprint(), "edited");
  expectIgnored(good, vision::TargetDetector(CalibrationTarget::aprilGrid({3, 2, 0.1, 0.3})).fingerprint(),
                "another target");
  expectIgnored("not a cache\n", detector.fingerprint(), "foreign file");
  std::remove(path.c_str());
}

TEST(DetectionCacheTest, ImageHashFollowsThePixels) {
  cv::Mat a(4, 5, CV_8UC1, cv::Scalar(7));
  const cv::Mat b = a.clone();
  EXPECT_EQ(vision::imageHash(a), vision::imageHash(b));
  a.at<unsigned char>(3, 4) = 8;
  EXPECT_NE(vision::imageHash(a), vision::imageHash(b));
  // A view of the same pixels inside a wider image hashes as the pixels, not the padding.
  cv::Mat wide(4, 9, CV_8UC1, cv::Scalar(1));
  b.copyTo(wide(cv::Rect(2, 0, 5, 4)));
  EXPECT_EQ(vision::imageHash(wide(cv::Rect(2, 0, 5, 4))), vision::imageHash(b));
}

TEST(DetectionSummaryTest, CountsImagesReasonsAndCorners) {
  vision::DetectionSummary summary;
  TargetDetection accepted;
  accepted.rejection = vision::RejectionReason::kNone;
  accepted.corner_ids = std::vector<int>(20, 0);
  summary.add(accepted);
  accepted.corner_ids = std::vector<int>(40, 0);
  accepted.tags_outside_grid = 3;
  summary.add(accepted);
  TargetDetection none;
  summary.add(none);
  none.rejection = vision::RejectionReason::kTooFewCorners;
  summary.add(none);
  EXPECT_EQ(summary.images(), 4);
  EXPECT_EQ(summary.accepted(), 2);
  EXPECT_EQ(summary.rejected(vision::RejectionReason::kNoTarget), 1);
  EXPECT_EQ(summary.rejected(vision::RejectionReason::kTooFewCorners), 1);
  EXPECT_EQ(summary.minCorners(), 20);
  EXPECT_EQ(summary.maxCorners(), 40);
  EXPECT_DOUBLE_EQ(summary.meanCorners(), 30.0);
  EXPECT_EQ(summary.text(),
            "4 images: 2 with the target (corners per image: min 20, mean 30.0, max 40); rejected: 1 no target, 1 too "
            "few corners; 3 tags of another grid ignored");
}

}  // namespace
}  // namespace obscal
