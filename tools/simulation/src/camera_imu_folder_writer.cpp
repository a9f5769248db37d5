#include "obscal/simulation/camera_imu_folder_writer.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <system_error>

#include <opencv2/imgcodecs.hpp>

#include "obscal/core/errors.h"
#include "obscal/simulation/imu_csv_writer.h"

namespace obscal {
namespace simulation {
namespace {

namespace fs = std::filesystem;

void writeText(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw Error("cannot write '" + path.string() + "'");
}

void writeFolderContents(const fs::path& root, const CameraImuRecording& recording, const CameraImuTopics& topics,
                         const ProgressCallback& progress) {
  const fs::path cam0 = root / "cam0";
  std::error_code error;
  fs::create_directories(cam0, error);
  if (error) throw Error("cannot create '" + cam0.string() + "': " + error.message());
  const CameraImuSideFiles side = cameraImuSideFiles(recording, topics);
  writeText(root / "camchain.yaml", side.camchain);
  writeText(root / "target.yaml", side.target);
  writeText(root / "imu.yaml", side.imu);
  writeText(root / "truth.yaml", side.truth);
  writeEurocImu((root / "imu0.csv").string(), recording.imu());
  const std::size_t total = recording.frameCount();
  for (std::size_t i = 0; i < total; ++i) {
    const CameraFrame frame = recording.frame(i);
    const fs::path png = cam0 / (std::to_string(frame.pose.t_c_ns) + ".png");
    bool written = false;
    try {
      written = cv::imwrite(png.string(), frame.rendered.image);
    } catch (const cv::Exception& e) {
      throw Error("cannot write '" + png.string() + "': " + e.what());
    }
    if (!written) throw Error("cannot write '" + png.string() + "'");
    if (progress) progress(i + 1, total);
  }
}

}  // namespace

void writeCameraImuFolder(const std::string& directory, const CameraImuRecording& recording,
                          const CameraImuTopics& topics, const ProgressCallback& progress) {
  const fs::path final_path = fs::path(directory).lexically_normal();
  std::error_code error;
  if (fs::exists(final_path, error) && !(fs::is_directory(final_path, error) && fs::is_empty(final_path, error))) {
    throw InvalidArgument("output folder '" + directory + "' exists and is not an empty directory");
  }
  const fs::path name = final_path.filename().empty() ? final_path.parent_path().filename() : final_path.filename();
  const fs::path parent = final_path.filename().empty() ? final_path.parent_path().parent_path() : final_path.parent_path();
  const fs::path temporary = (parent.empty() ? fs::path(".") : parent) /
                             (name.string() + ".partial-" + std::to_string(::getpid()));
  fs::remove_all(temporary, error);
  try {
    writeFolderContents(temporary, recording, topics, progress);
    fs::rename(temporary, final_path, error);
    if (error) throw Error("cannot rename '" + temporary.string() + "' to '" + directory + "': " + error.message());
  } catch (...) {
    std::error_code ignored;
    fs::remove_all(temporary, ignored);
    throw;
  }
}

}  // namespace simulation
}  // namespace obscal
