#include "aprilgrid_finder.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>

#include <apriltag/apriltag.h>
#include <apriltag/tag36h11.h>
#include <opencv2/imgproc.hpp>

#include "corner_refinement.h"

namespace obscal {
namespace vision {
namespace detail {
namespace {

// Kalibr's tags have a black border two bits wide (kalibr_create_target_pdf, borderBits = 2);
// libapriltag's tag36h11 has one: its 8-bit-wide square becomes 10 bits, each data bit one further in.
constexpr int kExtraBorderBits = 1;

// libapriltag's pixel coordinates put the centre of the first pixel at (0.5, 0.5); OpenCV's at (0, 0).
constexpr float kLibraryPixelOffset = 0.5f;

// How far towards the grown-white image the image for libapriltag is brightened (about the pixels by
// which each black edge moves in).
constexpr double kSeparationStrengths[] = {0.5, 0.25};

// The refinement window's half size as a fraction of the junction's clear radius: the window is
// square in the image, so for a tag turned by 45 degrees its corner reaches sqrt(2) times further.
constexpr double kWindowFraction = 0.8;

// Beyond this fraction of the tag's side from a corner, the tag's data bits begin (2 of 10 bits).
constexpr double kBorderFraction = 0.2;

struct Tag {
  int id;
  std::array<cv::Point2f, 4> corners;  // libapriltag's order: bl, br, tr, tl of the upright tag
};

// The tag's corners as they are in `image`: libapriltag found them on an image with black shrunk by
// shrink_px, so each of the tag's edges lies that much further out (for a near-right angle at the
// corner, the corner moves by the sum of the unit vectors along its two edges, outwards).
std::array<cv::Point2f, 4> undoShrink(const std::array<cv::Point2f, 4>& shrunk, float shrink_px) {
  std::array<cv::Point2f, 4> corners;
  for (int j = 0; j < 4; ++j) {
    const cv::Point2f p = shrunk[j];
    const cv::Point2f from_previous = p - shrunk[(j + 3) % 4];
    const cv::Point2f from_next = p - shrunk[(j + 1) % 4];
    corners[j] = p + shrink_px * (from_previous / static_cast<float>(cv::norm(from_previous)) +
                                  from_next / static_cast<float>(cv::norm(from_next)));
  }
  return corners;
}

double shortestSide(const std::array<cv::Point2f, 4>& corners) {
  double shortest = cv::norm(corners[0] - corners[3]);
  for (int i = 0; i < 3; ++i) shortest = std::min(shortest, static_cast<double>(cv::norm(corners[i + 1] - corners[i])));
  return shortest;
}

}  // namespace

AprilGridFinder::AprilGridFinder(const CalibrationTarget& target, const TargetDetectorOptions& options)
    : target_(target), options_(options), library_family_(tag36h11_create()) {
  kalibr_family_ = new apriltag_family_t(*library_family_);
  kalibr_family_->width_at_border += 2 * kExtraBorderBits;
  kalibr_family_->total_width += 2 * kExtraBorderBits;
  bit_x_.assign(library_family_->bit_x, library_family_->bit_x + library_family_->nbits);
  bit_y_.assign(library_family_->bit_y, library_family_->bit_y + library_family_->nbits);
  for (unsigned& x : bit_x_) x += kExtraBorderBits;
  for (unsigned& y : bit_y_) y += kExtraBorderBits;
  kalibr_family_->bit_x = bit_x_.data();
  kalibr_family_->bit_y = bit_y_.data();
  kalibr_family_->impl = nullptr;  // libapriltag builds its decoding table here, and frees it with the detector
  detector_ = apriltag_detector_create();
  detector_->quad_decimate = static_cast<float>(options.quad_decimate);
  detector_->nthreads = 1;
  apriltag_detector_add_family_bits(detector_, kalibr_family_, options.max_corrected_bits);
}

AprilGridFinder::~AprilGridFinder() {
  apriltag_detector_destroy(detector_);
  delete kalibr_family_;
  tag36h11_destroy(library_family_);
}

TargetDetection AprilGridFinder::find(const cv::Mat& image) {
  // Kalibr's corner squares touch the tags at their corners: libapriltag's segmentation merges them
  // with the tag into one black region wherever a pixel at the junction falls on the black side, and
  // then finds no tag outline. Brightening towards the 3 x 3 maximum (which grows white by one pixel)
  // separates them; too much of it erases the bits of small tags. Two strengths, merged by id, find
  // the tags either finds; the corners are refined on the original image.
  cv::Mat grown;
  cv::dilate(image, grown, cv::Mat());
  TargetDetection detection;
  std::map<int, std::vector<Tag>> by_id;
  for (const double strength : kSeparationStrengths) {
    cv::Mat separated;
    cv::addWeighted(image, 1.0 - strength, grown, strength, 0.0, separated);
    image_u8_t wrapped{separated.cols, separated.rows, static_cast<int32_t>(separated.step[0]), separated.data};
    const std::unique_ptr<zarray_t, void (*)(zarray_t*)> found(apriltag_detector_detect(detector_, &wrapped),
                                                               apriltag_detections_destroy);
    std::map<int, std::vector<Tag>> pass;
    int outside = 0;
    for (int i = 0; i < zarray_size(found.get()); ++i) {
      apriltag_detection_t* d = nullptr;
      zarray_get(found.get(), i, &d);
      if (d->id < 0 || d->id >= target_.tagCount()) {
        ++outside;
        continue;
      }
      std::array<cv::Point2f, 4> shrunk;
      for (int j = 0; j < 4; ++j) {
        shrunk[j] = cv::Point2f(static_cast<float>(d->p[j][0]) - kLibraryPixelOffset,
                                static_cast<float>(d->p[j][1]) - kLibraryPixelOffset);
      }
      pass[d->id].push_back(Tag{d->id, undoShrink(shrunk, static_cast<float>(strength))});
    }
    detection.tags_outside_grid = std::max(detection.tags_outside_grid, outside);
    for (auto& [id, tags] : pass) by_id.emplace(id, std::move(tags));  // a tag found before stays
  }
  if (by_id.empty()) {
    detection.rejection =
        detection.tags_outside_grid > 0 ? RejectionReason::kForeignTagsOnly : RejectionReason::kNoTarget;
    return detection;
  }

  const double spacing = target_.aprilGridParameters().tag_spacing;
  const double junction_fraction = std::min(kBorderFraction, spacing > 0.0 ? spacing : kBorderFraction);
  std::vector<std::pair<int, Eigen::Vector2d>> corners;
  for (auto& [id, tags] : by_id) {
    if (tags.size() != 1) {  // one grid tag seen twice: neither can be trusted
      detection.tags_dropped += static_cast<int>(tags.size());
      continue;
    }
    const std::array<cv::Point2f, 4>& estimate = tags.front().corners;
    const double clear_radius_px = junction_fraction * shortestSide(estimate);
    const int half = std::clamp(static_cast<int>(std::floor(kWindowFraction * clear_radius_px)), 1,
                                options_.max_subpixel_half_window_px);
    std::vector<cv::Point2f> refined(estimate.begin(), estimate.end());
    bool inside = true;
    for (cv::Point2f& p : refined) inside = inside && refineJunction(image, half, &p);
    if (!inside) {
      ++detection.tags_dropped;
      continue;
    }
    bool stayed = true;
    for (int j = 0; j < 4; ++j) {
      stayed = stayed && cv::norm(refined[j] - estimate[j]) <= options_.max_subpixel_displacement_px;
    }
    if (!stayed) {
      ++detection.tags_dropped;
      continue;
    }
    const std::array<int, 4> ids = target_.aprilTagCorners(id);
    for (int j = 0; j < 4; ++j) corners.emplace_back(ids[j], Eigen::Vector2d(refined[j].x, refined[j].y));
  }
  std::sort(corners.begin(), corners.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [id, pixel] : corners) {
    detection.corner_ids.push_back(id);
    detection.corner_pixels.push_back(pixel);
  }
  detection.rejection = RejectionReason::kNone;  // the caller applies min_corners
  return detection;
}

}  // namespace detail
}  // namespace vision
}  // namespace obscal
