#include "obscal/vision/detection_cache.h"

#include <algorithm>
#include <cinttypes>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <utility>
#include <vector>

#include "obscal/io/atomic_file.h"

namespace obscal {
namespace vision {
namespace {

constexpr const char* kFormatLine = "obscal detection cache 1";
constexpr std::uint64_t kFnvOffset = 14695981039346656037ull;
constexpr std::uint64_t kFnvPrime = 1099511628211ull;

std::uint64_t fnv1a(const unsigned char* data, std::size_t size, std::uint64_t hash = kFnvOffset) {
  for (std::size_t i = 0; i < size; ++i) hash = (hash ^ data[i]) * kFnvPrime;
  return hash;
}

std::uint64_t fnv1a(const std::string& text) {
  return fnv1a(reinterpret_cast<const unsigned char*>(text.data()), text.size());
}

std::string hex(std::uint64_t value) {
  char text[17];
  std::snprintf(text, sizeof(text), "%016" PRIx64, value);
  return text;
}

bool parseHex(const std::string& text, std::uint64_t* value) {
  if (text.size() != 16 || text.find_first_not_of("0123456789abcdef") != std::string::npos) return false;
  *value = std::stoull(text, nullptr, 16);
  return true;
}

std::string exact(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.17g", value);
  return text;
}

// A line's words, and whether nothing follows the ones read.
class Words {
 public:
  explicit Words(const std::string& line) : in_(line) {}
  template <typename T>
  bool read(T* value) {
    return static_cast<bool>(in_ >> *value);
  }
  bool done() {
    std::string rest;
    return !(in_ >> rest);
  }

 private:
  std::istringstream in_;
};

}  // namespace

std::uint64_t imageHash(const cv::Mat& image) {
  const int header[3] = {image.rows, image.cols, image.type()};
  std::uint64_t hash = fnv1a(reinterpret_cast<const unsigned char*>(header), sizeof(header));
  const std::size_t row_bytes = image.cols * image.elemSize();
  for (int r = 0; r < image.rows; ++r) hash = fnv1a(image.ptr<unsigned char>(r), row_bytes, hash);
  return hash;
}

DetectionCache::DetectionCache(std::string path, std::string fingerprint)
    : path_(std::move(path)), fingerprint_(std::move(fingerprint)) {
  load();
}

void DetectionCache::load() {
  std::ifstream file(path_, std::ios::binary);
  if (!file) return;  // no cache yet
  std::ostringstream buffer;
  buffer << file.rdbuf();
  const std::string text = buffer.str();
  std::unordered_map<std::uint64_t, TargetDetection> loaded;
  auto ignore = [&](const std::string& why) {
    note_ = "detection cache " + path_ + " ignored (" + why + "); detecting again";
  };

  // The last line is the checksum of everything before it: a truncated or edited file fails it.
  const std::size_t end_line = text.rfind("\nend ");
  if (text.empty() || text.back() != '\n' || end_line == std::string::npos) return ignore("no end line: truncated");
  const std::string before_end = text.substr(0, end_line + 1);
  std::size_t count = 0;
  {
    Words end(text.substr(end_line + 1, text.size() - end_line - 2));
    std::string keyword, checksum;
    std::uint64_t stored = 0;
    if (!end.read(&keyword) || !end.read(&count) || !end.read(&checksum) || !end.done() ||
        !parseHex(checksum, &stored)) {
      return ignore("malformed end line");
    }
    if (stored != fnv1a(before_end)) return ignore("checksum mismatch: corrupt or edited");
  }
  std::istringstream lines(before_end);
  std::string line;
  int number = 0;
  auto fail = [&](const std::string& why) { ignore("line " + std::to_string(number) + ": " + why); };
  std::getline(lines, line);
  ++number;
  if (line != kFormatLine) return fail("not an obscal detection cache of this format");
  std::getline(lines, line);
  ++number;
  if (line != "fingerprint " + fingerprint_) return fail("written for another target, detector or options");
  while (std::getline(lines, line)) {
    ++number;
    Words words(line);
    std::string keyword, hash_text;
    int reason = 0, corners = 0;
    TargetDetection detection;
    std::uint64_t hash = 0;
    if (!words.read(&keyword) || keyword != "image" || !words.read(&hash_text) || !parseHex(hash_text, &hash) ||
        !words.read(&reason) || !words.read(&detection.tags_outside_grid) || !words.read(&detection.tags_dropped) ||
        !words.read(&corners) || !words.done() || reason < 0 || reason >= kRejectionReasonCount || corners < 0 ||
        (reason != 0 && corners != 0) || loaded.count(hash)) {
      return fail("malformed image record");
    }
    detection.rejection = static_cast<RejectionReason>(reason);
    for (int k = 0; k < corners; ++k) {
      if (!std::getline(lines, line)) return fail("missing corner records");
      ++number;
      Words corner(line);
      int id = 0;
      double u = 0.0, v = 0.0;
      if (!corner.read(&keyword) || keyword != "corner" || !corner.read(&id) || !corner.read(&u) || !corner.read(&v) ||
          !corner.done() || (!detection.corner_ids.empty() && id <= detection.corner_ids.back())) {
        return fail("malformed corner record");
      }
      detection.corner_ids.push_back(id);
      detection.corner_pixels.emplace_back(u, v);
    }
    loaded.emplace(hash, std::move(detection));
  }
  if (loaded.size() != count) return fail("the end line counts " + std::to_string(count) + " images");
  entries_ = std::move(loaded);
}

const TargetDetection* DetectionCache::find(std::uint64_t image_hash) {
  const auto it = entries_.find(image_hash);
  if (it == entries_.end()) return nullptr;
  ++hits_;
  return &it->second;
}

void DetectionCache::insert(std::uint64_t image_hash, const TargetDetection& detection) {
  entries_[image_hash] = detection;
  modified_ = true;
}

void DetectionCache::save() {
  if (!modified_) return;
  std::vector<std::uint64_t> hashes;
  hashes.reserve(entries_.size());
  for (const auto& entry : entries_) hashes.push_back(entry.first);
  std::sort(hashes.begin(), hashes.end());
  std::string text = std::string(kFormatLine) + "\nfingerprint " + fingerprint_ + "\n";
  for (std::uint64_t hash : hashes) {
    const TargetDetection& d = entries_.at(hash);
    text += "image " + hex(hash) + " " + std::to_string(static_cast<int>(d.rejection)) + " " +
            std::to_string(d.tags_outside_grid) + " " + std::to_string(d.tags_dropped) + " " +
            std::to_string(d.cornerCount()) + "\n";
    for (int k = 0; k < d.cornerCount(); ++k) {
      text += "corner " + std::to_string(d.corner_ids[k]) + " " + exact(d.corner_pixels[k].x()) + " " +
              exact(d.corner_pixels[k].y()) + "\n";
    }
  }
  text += "end " + std::to_string(hashes.size()) + " " + hex(fnv1a(text)) + "\n";
  io::writeTextFileAtomically(path_, text);
  modified_ = false;
}

TargetDetection detectCached(TargetDetector& detector, DetectionCache& cache, const cv::Mat& image) {
  const std::uint64_t hash = imageHash(image);
  if (const TargetDetection* cached = cache.find(hash)) return *cached;
  TargetDetection detection = detector.detect(image);
  cache.insert(hash, detection);
  return detection;
}

}  // namespace vision
}  // namespace obscal
