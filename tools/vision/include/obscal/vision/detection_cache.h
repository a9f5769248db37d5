// A file of target detections keyed by image content, so that a rerun on the same images does not
// detect again.
//
// Contract
//   imageHash(image): a 64-bit FNV-1a hash of the image's size, type and pixels, row by row (the
//   padding of a non-continuous cv::Mat is not hashed); equal pixels give equal hashes.
//   DetectionCache(path, fingerprint) loads path when it exists and was written under the same
//   fingerprint (TargetDetector::fingerprint(): the detector's version, the libraries', the target and
//   the options). A missing file is an empty cache. A file that is corrupt, truncated (its checksum
//   line is checked), of another format or written under another fingerprint is ignored, never
//   trusted: the cache starts empty and note() says why and names the file. It never throws on load.
//   find(hash) returns the stored detection or nullptr, and counts hits(). save() writes every entry
//   atomically (io/atomic_file.h: complete under its name or not at all) and throws obscal::Error
//   naming the path when it cannot; it writes nothing when nothing was inserted since the load.
//   detectCached() consults the cache first and inserts what it had to detect.
//
// File format (text, one record per line; pixels with 17 significant digits, so they read back bit
// for bit):
//   obscal detection cache 1
//   fingerprint <TargetDetector::fingerprint()>
//   image <hash, 16 hex digits> <rejection reason, integer> <tags_outside_grid> <tags_dropped> <corner count>
//   corner <id> <u> <v>            (corner count lines after each image line)
//   end <count of image lines> <FNV-1a of every byte before this line, 16 hex digits>
//
// Memory layout: an unordered_map from hash to TargetDetection.
#pragma once

#include <cstdint>
#include <string>
#include <unordered_map>

#include <opencv2/core.hpp>

#include "obscal/vision/target_detector.h"

namespace obscal {
namespace vision {

std::uint64_t imageHash(const cv::Mat& image);

class DetectionCache {
 public:
  DetectionCache(std::string path, std::string fingerprint);

  // Why the file was not used (empty when it was used, or did not exist).
  const std::string& note() const { return note_; }
  const TargetDetection* find(std::uint64_t image_hash);
  void insert(std::uint64_t image_hash, const TargetDetection& detection);
  void save();

  std::size_t size() const { return entries_.size(); }
  int hits() const { return hits_; }

 private:
  void load();

  std::string path_;
  std::string fingerprint_;
  std::string note_;
  std::unordered_map<std::uint64_t, TargetDetection> entries_;
  int hits_ = 0;
  bool modified_ = false;
};

// The cached detection of `image`, or detector.detect(image), inserted into the cache.
TargetDetection detectCached(TargetDetector& detector, DetectionCache& cache, const cv::Mat& image);

}  // namespace vision
}  // namespace obscal
