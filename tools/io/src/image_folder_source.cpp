#include "obscal/io/image_folder_source.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include <opencv2/imgcodecs.hpp>

#include "obscal/io/decimal.h"
#include "obscal/io/input_error.h"
#include "obscal/io/printable_text.h"
#include "sample_sequence.h"

namespace obscal::io {

const std::vector<std::string> kImageExtensions = {".png", ".jpg", ".jpeg", ".pgm", ".ppm", ".pbm",
                                                   ".bmp", ".tif", ".tiff"};

namespace {

namespace fs = std::filesystem;

std::string lowerCase(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

// Kalibr's camera folders: cam followed by digits.
std::optional<int> cameraIndex(const std::string& name) {
  if (name.size() < 4 || name.size() > 9 || name.compare(0, 3, "cam") != 0 ||
      name.find_first_not_of("0123456789", 3) != std::string::npos) {
    return std::nullopt;
  }
  return std::stoi(name.substr(3));
}

// The stamp of an image file name "<t_ns>.<image extension>", or the reason it is none.
std::optional<Timestamp> stampOfName(const std::string& name, std::string& why) {
  const std::size_t dot = name.rfind('.');
  const std::string stem = dot == std::string::npos ? name : name.substr(0, dot);
  const std::string extension = dot == std::string::npos ? "" : lowerCase(name.substr(dot));
  if (std::find(kImageExtensions.begin(), kImageExtensions.end(), extension) == kImageExtensions.end()) {
    why = "has no image extension (expected <t_ns> with one of .png, .jpg, .jpeg, .pgm, .ppm, .pbm, .bmp, .tif, .tiff)";
    return std::nullopt;
  }
  const std::optional<std::int64_t> t_ns = stem.empty() || stem.find_first_not_of("0123456789") != std::string::npos
                                               ? std::nullopt
                                               : parseNanoseconds(stem);
  if (!t_ns || !isPlausibleStamp(*t_ns)) {
    why = "is not named by its stamp in integer nanoseconds (<t_ns>" + extension + ")";
    return std::nullopt;
  }
  return *t_ns;
}

}  // namespace

std::vector<std::string> imageFolderCameras(const std::string& directory) {
  std::vector<std::pair<int, std::string>> cameras;
  std::error_code error;
  for (const fs::directory_entry& entry : fs::directory_iterator(directory, error)) {
    const std::string name = entry.path().filename().string();
    const std::optional<int> index = cameraIndex(name);
    if (index && entry.is_directory(error)) cameras.emplace_back(*index, name);
  }
  std::sort(cameras.begin(), cameras.end());
  std::vector<std::string> names;
  for (const auto& camera : cameras) names.push_back(camera.second);
  return names;
}

ImageFolderSource::ImageFolderSource(const std::string& directory, const std::string& camera, const ReadOptions& options)
    : directory_(directory), camera_directory_((fs::path(directory) / camera).string()) {
  std::error_code error;
  if (!fs::is_directory(directory, error)) {
    throw InputError(directory, 0, "is not a folder (expected Kalibr's layout: <folder>/cam0/<t_ns>.png, <folder>/imu0.csv)");
  }
  if (!fs::is_directory(camera_directory_, error)) {
    std::string present;
    for (const std::string& name : imageFolderCameras(directory)) present += (present.empty() ? "" : ", ") + name;
    throw InputError(directory, 0, "has no camera folder '" + printableText(camera) + "' (camera folders present: " +
                                       (present.empty() ? "none" : present) + ")");
  }
  report_.source = camera_directory_;
  report_.format = "kalibr-folder";
  std::vector<std::pair<std::string, std::string>> entries;  // name, path
  for (const fs::directory_entry& entry : fs::directory_iterator(camera_directory_, error)) {
    entries.emplace_back(entry.path().filename().string(), entry.path().string());
  }
  if (error) throw InputError(camera_directory_, 0, "cannot list the folder: " + error.message());
  std::sort(entries.begin(), entries.end());
  report_.data_lines = entries.size();
  std::vector<std::pair<StampedFile, std::string>> stamped;  // file, name
  for (const auto& [name, path] : entries) {
    std::string why;
    const std::optional<Timestamp> t_ns = stampOfName(name, why);
    if (!t_ns || !fs::is_regular_file(path, error)) {
      detail::rejectLine(camera_directory_, 0,
                         "file " + quotedField(name) + " " + (t_ns ? std::string("is not a regular file") : why), options,
                         report_);
      continue;
    }
    stamped.push_back({{*t_ns, path}, name});
  }
  std::stable_sort(stamped.begin(), stamped.end(),
                   [](const auto& a, const auto& b) { return a.first.t_ns < b.first.t_ns; });
  for (std::size_t k = 0; k < stamped.size(); ++k) {
    if (!files_.empty() && files_.back().t_ns == stamped[k].first.t_ns) {
      const std::string kept = fs::path(files_.back().path).filename().string();
      detail::rejectLine(camera_directory_, 0,
                         "files " + quotedField(kept) + " and " + quotedField(stamped[k].second) + " carry the same stamp " +
                             std::to_string(stamped[k].first.t_ns) + " ns",
                         options, report_);
      ++report_.conflicting_duplicates;
      continue;
    }
    files_.push_back(stamped[k].first);
  }
  const std::size_t malformed = report_.invalid_lines - report_.conflicting_duplicates;
  if (malformed > 0 && static_cast<double>(malformed) > options.max_invalid_fraction * static_cast<double>(entries.size())) {
    throw InputError(camera_directory_, 0,
                     std::to_string(malformed) + " of " + std::to_string(entries.size()) +
                         " files are not images named by their stamp; first: " + report_.issues.front().message);
  }
  if (files_.empty()) throw InputError(camera_directory_, 0, "holds no image named <t_ns>.png (or another image extension)");
  report_.accepted = files_.size();
}

std::optional<ImageFrame> ImageFolderSource::next() {
  if (next_ == files_.size()) return std::nullopt;
  const StampedFile& file = files_[next_++];
  cv::Mat image;
  try {
    image = cv::imread(file.path, cv::IMREAD_GRAYSCALE);
  } catch (const cv::Exception& e) {
    throw InputError(file.path, 0, std::string("cannot read the image: ") + printableText(e.what()));
  }
  if (image.empty() || image.type() != CV_8UC1) {
    throw InputError(file.path, 0, "cannot read the image (unreadable, truncated, or not an image OpenCV can decode)");
  }
  return ImageFrame{file.t_ns, image, file.path};
}

std::optional<std::string> ImageFolderSource::imuFile() const {
  const fs::path path = fs::path(directory_) / "imu0.csv";
  std::error_code error;
  if (!fs::is_regular_file(path, error)) return std::nullopt;
  return path.string();
}

}  // namespace obscal::io
