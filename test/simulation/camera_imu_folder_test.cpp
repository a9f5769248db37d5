// The camera-IMU folder (camera_imu_folder_writer.h) reads back through the project's readers with
// the same stamps, pixels, IMU samples and YAML numbers, and is never left half-written.
#include "obscal/simulation/camera_imu_folder_writer.h"

#include <filesystem>
#include <fstream>
#include <optional>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "obscal/core/errors.h"
#include "obscal/io/image_folder_source.h"
#include "obscal/io/imu_files.h"
#include "obscal/io/kalibr_camchain.h"
#include "obscal/io/kalibr_imu_config.h"
#include "obscal/io/kalibr_target_config.h"
#include "expect_recorded_frames.h"
#include "test_directory.h"

namespace obscal {
namespace simulation {
namespace {

CameraImuOptions shortRecording() {
  CameraImuOptions options;
  options.motion.duration_s = 0.5;
  options.camera = scaledCamera(eurocCam0(), 0.5);
  options.render.supersampling = 1;
  options.target = defaultCheckerboard();
  options.seed = 9;
  return options;
}

TEST(CameraImuFolderTest, ReadsBackWithTheSameStampsPixelsImuAndNumbers) {
  const TestDirectory directory;
  const CameraImuRecording recording = simulateCameraImu(shortRecording());
  const std::string folder = directory.file("recording");
  std::size_t last_progress = 0;
  writeCameraImuFolder(folder, recording, {}, [&](std::size_t done, std::size_t total) {
    EXPECT_EQ(done, last_progress + 1);
    EXPECT_EQ(total, recording.frameCount());
    last_progress = done;
  });
  EXPECT_EQ(last_progress, recording.frameCount());

  io::ImageFolderSource source(folder);
  expectRecordedFrames(source, recording);

  ASSERT_TRUE(source.imuFile().has_value());
  const std::vector<io::ImuReading> imu = io::readImuFile(*source.imuFile());
  ASSERT_EQ(imu.size(), recording.imu().size());
  for (std::size_t k = 0; k < imu.size(); ++k) {
    EXPECT_EQ(imu[k].t_ns, recording.imu()[k].t_ns);
    EXPECT_EQ(imu[k].gyro, recording.imu()[k].gyro_b);
    EXPECT_EQ(imu[k].accel, recording.imu()[k].accel_b);
  }

  const CameraImuOptions& o = recording.options();
  const std::vector<io::KalibrCamera> chain = io::readKalibrCamchain(folder + "/camchain.yaml");
  ASSERT_EQ(chain.size(), 1u);
  EXPECT_EQ(chain[0].camera.intrinsics(), o.camera.camera.intrinsics());
  EXPECT_EQ(chain[0].camera.distortionCoeffs(), o.camera.camera.distortionCoeffs());
  EXPECT_EQ(chain[0].camera.model(), DistortionModel::kRadTan);
  EXPECT_EQ(chain[0].width, 376);
  EXPECT_EQ(chain[0].height, 240);
  EXPECT_FALSE(chain[0].T_cam_imu.has_value()) << "the camchain must not hold the answer";
  EXPECT_FALSE(chain[0].timeshift_cam_imu_s.has_value());
  EXPECT_EQ(chain[0].rostopic, std::optional<std::string>("/cam0/image_raw"));

  const CalibrationTarget target = io::readKalibrTargetConfig(folder + "/target.yaml");
  EXPECT_EQ(target.kind(), TargetKind::kCheckerboard);
  EXPECT_EQ(target.checkerboardParameters().corner_cols, 7);
  EXPECT_EQ(target.checkerboardParameters().corner_rows, 6);
  EXPECT_EQ(target.checkerboardParameters().row_spacing_m, 0.06);

  const io::KalibrImuConfig imu_config = io::readKalibrImuConfig(folder + "/imu.yaml");
  EXPECT_EQ(imu_config.gyroscope_noise_density, o.imu.noise.gyroscope_noise_density);
  EXPECT_EQ(imu_config.gyroscope_random_walk, o.imu.noise.gyroscope_random_walk);
  EXPECT_EQ(imu_config.accelerometer_noise_density, o.imu.noise.accelerometer_noise_density);
  EXPECT_EQ(imu_config.accelerometer_random_walk, o.imu.noise.accelerometer_random_walk);
  EXPECT_EQ(imu_config.rate_hz, 200.0);
  EXPECT_EQ(imu_config.rostopic, std::optional<std::string>("/imu0"));

  // The truth: T_imu_cam = T_bc, T_cam_imu its inverse, Kalibr's timeshift = tau_bc.
  const YAML::Node truth = YAML::LoadFile(folder + "/truth.yaml");
  const Eigen::Matrix4d T_bc = o.extrinsic.T_bc.matrix(), T_cb = o.extrinsic.T_bc.inverse().matrix();
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      EXPECT_EQ(truth["T_imu_cam"][i][j].as<double>(), T_bc(i, j));
      EXPECT_EQ(truth["T_cam_imu"][i][j].as<double>(), T_cb(i, j));
    }
  }
  EXPECT_EQ(truth["timeshift_cam_imu"].as<double>(), 0.005);
  EXPECT_EQ(truth["motion"]["type"].as<std::string>(), "target-wave");
  EXPECT_EQ(truth["images"]["frames"].as<std::size_t>(), recording.frameCount());

  // Nothing else beside the folder: the temporary sibling is gone.
  std::size_t entries = 0;
  for (const auto& entry : std::filesystem::directory_iterator(directory.path())) {
    (void)entry;
    ++entries;
  }
  EXPECT_EQ(entries, 1u);
}

TEST(CameraImuFolderTest, RefusesAFolderThatHasContentAndLeavesItUntouched) {
  const TestDirectory directory;
  const CameraImuRecording recording = simulateCameraImu(shortRecording());
  const std::string folder = directory.file("recording");
  std::filesystem::create_directories(folder);
  std::ofstream(folder + "/keep.txt") << "mine";
  EXPECT_THROW(writeCameraImuFolder(folder, recording), InvalidArgument);
  EXPECT_TRUE(std::filesystem::exists(folder + "/keep.txt"));
  EXPECT_FALSE(std::filesystem::exists(folder + "/cam0"));
}

TEST(CameraImuFolderTest, AFailedWriteLeavesNoFolder) {
  const TestDirectory directory;
  const CameraImuRecording recording = simulateCameraImu(shortRecording());
  const std::string folder = directory.file("recording");
  EXPECT_THROW(writeCameraImuFolder(folder, recording, {},
                                    [](std::size_t done, std::size_t) {
                                      if (done == 3) throw Error("interrupted");
                                    }),
               Error);
  std::size_t entries = 0;
  for (const auto& entry : std::filesystem::directory_iterator(directory.path())) {
    (void)entry;
    ++entries;
  }
  EXPECT_EQ(entries, 0u);
}

}  // namespace
}  // namespace simulation
}  // namespace obscal
