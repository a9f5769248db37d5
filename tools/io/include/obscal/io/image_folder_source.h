// Images from a folder in Kalibr's bagcreater layout (kalibr_bagcreater --folder):
//   <dir>/cam0/<t_ns>.png, <dir>/cam1/<t_ns>.png, ...   one image per file, named by its stamp in
//                                                      integer nanoseconds
//   <dir>/imu0.csv                                     the IMU, EuRoC's CSV (imu_files.h reads it)
//
// Contract (ImageSource, image_source.h; ROS-free)
//   The constructor lists <dir>/<camera> without decoding anything. A name that is not an integer
//   stamp (digits only, within isPlausibleStamp) with an image extension (kImageExtensions, any
//   case), a subfolder or a hidden file among the images, is an invalid entry, handled as the
//   file readers handle invalid lines (pose_files.h): it throws InputError naming the folder and
//   the file, unless ReadOptions::skip_invalid_lines, which skips and counts it in report();
//   even then, more than ReadOptions::max_invalid_fraction of invalid entries throws. Two files
//   with the same stamp ("0123.png", "123.png", "123.jpg") are an invalid entry naming both (the
//   first in name order is kept when skipping). A missing folder, a folder without the camera
//   (the message lists the camN folders present) or without any image throws InputError.
//   next() reads the files in stamp order with cv::imread as 8-bit gray (a 16-bit image keeps its
//   high byte, as image_decoding.h); an unreadable file throws InputError naming it.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "obscal/io/image_source.h"
#include "obscal/io/pose_files.h"

namespace obscal::io {

// The file extensions of images, lower case; a name's extension is compared case-insensitively.
extern const std::vector<std::string> kImageExtensions;

class ImageFolderSource : public ImageSource {
 public:
  explicit ImageFolderSource(const std::string& directory, const std::string& camera = "cam0",
                             const ReadOptions& options = {});

  std::size_t frameCount() const override { return files_.size(); }
  std::optional<ImageFrame> next() override;
  const std::string& description() const override { return camera_directory_; }

  // The entries read and skipped (data_lines counts every entry of the camera folder).
  const ReadReport& report() const { return report_; }
  // <dir>/imu0.csv when the folder has one.
  std::optional<std::string> imuFile() const;

 private:
  struct StampedFile {
    Timestamp t_ns = 0;
    std::string path;
  };

  std::string directory_;
  std::string camera_directory_;
  std::vector<StampedFile> files_;  // sorted by stamp
  std::size_t next_ = 0;
  ReadReport report_;
};

// The camera folders (camN) of a bagcreater folder, sorted by N; empty if none.
std::vector<std::string> imageFolderCameras(const std::string& directory);

}  // namespace obscal::io
