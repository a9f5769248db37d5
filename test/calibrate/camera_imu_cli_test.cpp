// obscal_calibrate --images: a camera calibrated against the IMU from images of a calibration target
// (issue 14). End to end on a small rendered recording with a known truth (the simulator's
// camera_imu_scenario.h: 20 s of its target wave, 10 Hz images at 376 x 240 with supersampling 2),
// the Kalibr camchain-imucam output read back, the
// detection cache on a rerun, and the bad inputs: each usage error named, intrinsics for another
// resolution, no target in view, a target file that is not the printed target.
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "obscal/io/atomic_file.h"
#include "obscal/io/kalibr_camchain.h"
#include "obscal/io/kalibr_target_config.h"
#include "obscal/simulation/camera_imu_folder_writer.h"
#include "obscal/simulation/imu_csv_writer.h"
#include "obscal/simulation/target_renderer.h"
#include "process_directory.h"
#include "result_file.h"
#include "tool_run.h"

namespace obscal::test {
namespace {

namespace fs = std::filesystem;

// EuRoC's cam0 at half resolution, 376 x 240.
const simulation::SimulatedCamera& halfEurocCamera() {
  static const simulation::SimulatedCamera camera = simulation::scaledCamera(simulation::eurocCam0(), 0.5);
  return camera;
}

// The recording, written once per test process as Kalibr's bagcreater folder (cam0/, imu0.csv,
// camchain.yaml, target.yaml, imu.yaml), with its truth.
struct CameraImuFolder {
  std::string folder, target_yaml, camchain_yaml, imu_yaml;
  SE3 T_bc;
  double tau_bc_s = 0.0;
  std::size_t images = 0;
  std::size_t images_with_corners = 0;  // images in which at least 16 corners are in view
  std::size_t imu_samples = 0;
};

const CameraImuFolder& recording() {
  static const CameraImuFolder folder = [] {
    simulation::CameraImuOptions o;
    o.motion.duration_s = 20.0;
    o.camera = halfEurocCamera();
    o.render.supersampling = 2;
    o.image_rate_hz = 10.0;
    o.blur_samples = 3;
    o.seed = 3;
    const simulation::CameraImuRecording r = simulation::simulateCameraImu(o);
    CameraImuFolder f;
    f.folder = processDirectory() + "camera_imu";
    simulation::writeCameraImuFolder(f.folder, r);
    f.target_yaml = f.folder + "/target.yaml";
    f.camchain_yaml = f.folder + "/camchain.yaml";
    f.imu_yaml = f.folder + "/imu.yaml";
    f.T_bc = o.extrinsic.T_bc;
    f.tau_bc_s = o.extrinsic.tau_bc_s;
    f.images = r.frameCount();
    f.imu_samples = r.imu().size();
    for (std::size_t i = 0; i < r.frameCount(); ++i) {
      std::vector<int> ids;
      std::vector<Eigen::Vector2d> pixels;
      r.cornersInView(i, &ids, &pixels);
      if (ids.size() >= 16) ++f.images_with_corners;
    }
    return f;
  }();
  return folder;
}

std::string recordingArguments(const CameraImuFolder& f) {
  return "--images " + f.folder + " --target " + f.target_yaml + " --camchain " + f.camchain_yaml + " --imu-config " +
         f.imu_yaml;
}

void expectRecovered(const nlohmann::json& parameter, int axis, double error, const std::string& what) {
  const double sigma = parameter.at("stddev")[axis].get<double>();
  const double tolerance = parameter.at("tolerance").get<double>();
  EXPECT_TRUE(parameter.at("trusted").get<bool>()) << what;
  EXPECT_LE(std::abs(error), std::min(4.0 * sigma, tolerance)) << what << " axis " << axis << ": sigma " << sigma;
}

TEST(CameraImuCliTest, RecoversTheCameraExtrinsicAndTimeShiftAndWritesKalibrsCamchain) {
  const CameraImuFolder& f = recording();
  const std::string output = processDirectory() + "camera_imu.json";
  const std::string camchain_out = processDirectory() + "camchain-imucam.yaml";
  const ToolRun run = runCalibrate(recordingArguments(f) + " --json -o " + output + " --camchain-out " + camchain_out);
  ASSERT_EQ(run.exit_code, 0) << run.out;
  const nlohmann::json result = readJson(output);
  const nlohmann::json& parameters = result.at("parameters");
  const SE3 T_bc = extrinsicOf(result);
  const double tau_bc_s = result.at("timeshift_sensor_body").get<double>();
  const Eigen::Vector3d dphi = rotationError(T_bc, f.T_bc);
  const Eigen::Vector3d dr = T_bc.translation() - f.T_bc.translation();
  for (int axis = 0; axis < 3; ++axis) {
    expectRecovered(parameters.at("extrinsic_rotation"), axis, dphi(axis), "rotation");
    expectRecovered(parameters.at("extrinsic_translation"), axis, dr(axis), "translation");
  }
  expectRecovered(parameters.at("time_offset"), 0, tau_bc_s - f.tau_bc_s, "time offset");

  // The summary counts every image; the renderer put the target in view of these many.
  const nlohmann::json& detection = result.at("input").at("camera").at("detection");
  EXPECT_EQ(detection.at("images").get<std::size_t>(), f.images);
  EXPECT_GE(detection.at("with_target").get<std::size_t>() + 2, f.images_with_corners);
  EXPECT_NE(run.out.find(std::to_string(f.images) + " images: "), std::string::npos) << run.out;
  EXPECT_EQ(result.at("calibrator_counts").at("rejected_bad_target_view").get<std::size_t>(), 0u);
  EXPECT_EQ(result.at("input").at("imu").at("used").get<std::size_t>(), f.imu_samples);

  // Kalibr's file: T_cam_imu the inverse of the result's T_imu_cam, the same time shift, the
  // intrinsics passed through exactly, the folder's topic.
  const std::vector<io::KalibrCamera> cameras = io::readKalibrCamchain(camchain_out);
  const std::vector<io::KalibrCamera> input = io::readKalibrCamchain(f.camchain_yaml);
  ASSERT_EQ(cameras.size(), 1u);
  const io::KalibrCamera& c = cameras[0];
  EXPECT_EQ(c.name, "cam0");
  ASSERT_TRUE(c.T_cam_imu && c.timeshift_cam_imu_s && c.rostopic);
  EXPECT_LT((c.T_cam_imu->inverse().matrix() - T_bc.matrix()).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_EQ(*c.timeshift_cam_imu_s, tau_bc_s);
  EXPECT_EQ(c.camera.intrinsics(), input[0].camera.intrinsics());
  EXPECT_EQ(c.camera.distortionCoeffs(), input[0].camera.distortionCoeffs());
  EXPECT_EQ(c.camera.model(), input[0].camera.model());
  EXPECT_EQ(c.width, input[0].width);
  EXPECT_EQ(c.height, input[0].height);
  EXPECT_EQ(*c.rostopic, "/cam0/image_raw");

  // A rerun detects nothing again: every detection comes from the cache beside the result, and the
  // estimate is the same (the split-half check, which only judges trust, is skipped to keep it short).
  const std::string again = processDirectory() + "camera_imu_again.json";
  const ToolRun rerun = runCalibrate(recordingArguments(f) + " --no-consistency-check --json -o " + again +
                                     " --detection-cache " + output + ".detections");
  ASSERT_EQ(rerun.exit_code, 0) << rerun.out;
  EXPECT_NE(rerun.out.find("(" + std::to_string(f.images) + " of " + std::to_string(f.images) + " images from it)"),
            std::string::npos)
      << rerun.out;
  EXPECT_EQ(readJson(again).at("input").at("camera").at("detection").at("cache").at("images_from_cache").get<std::size_t>(),
            f.images);
  EXPECT_EQ(extrinsicOf(readJson(again)).matrix(), T_bc.matrix());
}

// A tiny folder for the refusals: `frames` images of the 6 x 6 AprilGrid seen head-on (or blank),
// 376 x 240, with an IMU file over their span, and a camchain of `width` x `height`.
struct TinyFolder {
  std::string folder, target_yaml, camchain_yaml;
};

TinyFolder tinyFolder(const std::string& name, bool show_target, int width = halfEurocCamera().width,
                      int height = halfEurocCamera().height) {
  const simulation::SimulatedCamera& camera = halfEurocCamera();
  TinyFolder t;
  t.folder = processDirectory() + name;
  fs::create_directories(fs::path(t.folder) / "cam0");
  const CalibrationTarget target = simulation::kalibrAprilGrid();
  const simulation::TargetRenderer renderer(target, camera.camera, camera.width, camera.height, {2, 30.0, 220.0, 128.0, {}});
  const Eigen::Vector3d centre = simulation::targetCentre(target);
  const SE3 T_ct = simulation::cameraLookingAt(centre + Eigen::Vector3d(0.05, -0.03, 0.9), centre);
  const Timestamp t0 = 1'700'000'000'000'000'000;
  for (int k = 0; k < 3; ++k) {
    const cv::Mat image = show_target ? renderer.render(T_ct).image
                                      : cv::Mat(camera.height, camera.width, CV_8UC1, cv::Scalar(200));
    cv::imwrite(t.folder + "/cam0/" + std::to_string(t0 + k * 100'000'000) + ".png", image);
  }
  std::vector<simulation::ImuSample> imu;
  for (int k = 0; k <= 100; ++k) {
    simulation::ImuSample u;
    u.t_ns = t0 - 100'000'000 + k * 5'000'000;
    u.accel_b = Eigen::Vector3d(0.0, 0.0, 9.80665);
    imu.push_back(u);
  }
  simulation::writeEurocImu(t.folder + "/imu0.csv", imu);
  t.target_yaml = t.folder + "/target.yaml";
  io::writeKalibrTargetConfig(t.target_yaml, target);
  t.camchain_yaml = t.folder + "/camchain.yaml";
  io::writeKalibrCamchainImucam(t.camchain_yaml, {io::KalibrCamera("cam0", camera.camera, width, height)});
  return t;
}

std::string tinyArguments(const TinyFolder& t) {
  return "--images " + t.folder + " --target " + t.target_yaml + " --camchain " + t.camchain_yaml;
}

// Exit 2, every fragment in the output, and neither the result nor the camchain on disk.
void expectRejected(const std::string& arguments, const std::vector<std::string>& fragments) {
  const std::string output = processDirectory() + "rejected.yaml";
  const std::string camchain_out = processDirectory() + "rejected-camchain.yaml";
  const ToolRun run = runCalibrate(arguments + " -q -o " + output + " --camchain-out " + camchain_out);
  EXPECT_EQ(run.exit_code, 2) << arguments << "\n" << run.out;
  for (const std::string& fragment : fragments) {
    EXPECT_NE(run.out.find(fragment), std::string::npos) << arguments << "\n" << run.out;
  }
  EXPECT_FALSE(exists(output)) << arguments;
  EXPECT_FALSE(exists(camchain_out)) << arguments;
}

TEST(CameraImuCliTest, UsageErrorsNameTheOption) {
  const TinyFolder t = tinyFolder("usage", true);
  const std::string images = tinyArguments(t);
  const std::string imu = t.folder + "/imu0.csv";
  const std::string bag = processDirectory() + "images.bag";  // only its existence matters here
  io::writeTextFileAtomically(bag, "not read");
  struct Case {
    std::string arguments;
    std::string message;
  };
  for (const Case& c : {
           Case{images + " --local " + imu, "--images calibrates the camera against the IMU: give no --local"},
           Case{images + " --global " + imu, "give no --global"},
           Case{images + " --global-position " + imu, "give no --global-position"},
           Case{images + " --local-topic /odom", "give no --local-topic"},
           Case{images + " --global-topic /pose", "give no --global-topic"},
           Case{images + " --bag " + bag, "--images takes the bag itself"},
           Case{"--images " + t.folder + " --camchain " + t.camchain_yaml, "--images needs --target"},
           Case{"--images " + t.folder + " --target " + t.target_yaml, "--images needs --camchain"},
           Case{images + " --imu " + imu + " --imu-topic /imu0", "give --imu FILE or --imu-topic T, not both"},
           Case{images + " --imu-topic /imu0", "--imu-topic reads a bag, but --images '" + t.folder + "' is a folder"},
           Case{"--images " + bag + " --target " + t.target_yaml + " --camchain " + t.camchain_yaml + " --imu-topic /imu0",
                "is a bag: give its --image-topic"},
           Case{"--images " + bag + " --image-topic /cam0/image_raw --target " + t.target_yaml + " --camchain " +
                    t.camchain_yaml,
                "is a bag: give its --imu-topic (or --imu FILE)"},
           Case{images + " --report r.html", "--report"},
           Case{"--imu " + imu + " --global " + imu + " --target " + t.target_yaml, "--target needs --images"},
           Case{"--imu " + imu + " --global " + imu + " --camchain " + t.camchain_yaml, "--camchain needs --images"},
           Case{"--imu " + imu + " --global " + imu + " --image-topic /cam0", "--image-topic needs --images"},
           Case{"--imu " + imu + " --global " + imu + " --camera cam1", "--camera needs --images"},
           Case{"--imu " + imu + " --global " + imu + " --pixel-noise 0.3", "--pixel-noise needs --images"},
           Case{images + " --pixel-noise -1", "--pixel-noise"},
           Case{images + " --camera cam3", "has no camera 'cam3' (--camera); it holds cam0"},
           Case{images + " --detection-cache " + t.camchain_yaml, "--detection-cache '" + t.camchain_yaml + "' is an input file"},
       }) {
    expectRejected(c.arguments, {c.message});
  }
  // --camchain-out on an input file, and on the result file.
  const ToolRun onto_input = runCalibrate(images + " -q --camchain-out " + t.camchain_yaml);
  EXPECT_EQ(onto_input.exit_code, 2) << onto_input.out;
  EXPECT_NE(onto_input.out.find("--camchain-out '" + t.camchain_yaml + "' is an input file"), std::string::npos)
      << onto_input.out;
  const std::string same = processDirectory() + "same.yaml";
  const ToolRun onto_output = runCalibrate(images + " -q -o " + same + " --camchain-out " + same);
  EXPECT_EQ(onto_output.exit_code, 2) << onto_output.out;
  EXPECT_NE(onto_output.out.find("--camchain-out '" + same + "' is also -o/--output"), std::string::npos)
      << onto_output.out;
  // --help lists the options of the camera.
  const ToolRun help = runCalibrate("--help");
  EXPECT_EQ(help.exit_code, 0);
  for (const char* option : {"--images", "--image-topic", "--target", "--camchain", "--camera", "--pixel-noise",
                             "--detection-cache", "--camchain-out"}) {
    EXPECT_NE(help.out.find(option), std::string::npos) << option;
  }
}

TEST(CameraImuCliTest, IntrinsicsForAnotherResolutionNameBothSizesAndTheFile) {
  const TinyFolder t = tinyFolder("resolution", true, 752, 480);
  expectRejected(tinyArguments(t), {t.camchain_yaml, "cam0.resolution is 752 x 480", "is 376 x 240",
                                    "the intrinsics are for another resolution"});
}

TEST(CameraImuCliTest, NoImageWithTheTargetNamesTheInput) {
  const TinyFolder t = tinyFolder("blank", false);
  expectRejected(tinyArguments(t), {t.folder + "/cam0", "no image shows the target of " + t.target_yaml,
                                    "3 images: 0 with the target; rejected: 3 no target"});
}

TEST(CameraImuCliTest, ATargetFileThatIsNotThePrintedTargetIsRefused) {
  const TinyFolder t = tinyFolder("wrong_target", true);
  // A checkerboard file for the AprilGrid's images: no image shows it.
  const std::string checkerboard = t.folder + "/checkerboard.yaml";
  io::writeKalibrTargetConfig(checkerboard, CalibrationTarget::checkerboard({7, 6, 0.04, 0.04}));
  expectRejected("--images " + t.folder + " --target " + checkerboard + " --camchain " + t.camchain_yaml,
                 {"no image shows the target of " + checkerboard, "3 no target"});
  // A 7 x 7 grid for the 6 x 6 print: every tag decodes, but at the wrong place in the grid, so no
  // image's corners give a camera pose.
  const std::string seven = t.folder + "/april_7x7.yaml";
  io::writeKalibrTargetConfig(seven, CalibrationTarget::aprilGrid({7, 7, 0.088, 0.3}));
  expectRejected("--images " + t.folder + " --target " + seven + " --camchain " + t.camchain_yaml,
                 {"the corners of none of the 3 images with the target give a camera pose", "--target " + seven});
  // A file that is not a target file at all names itself and the key at fault.
  const std::string broken = t.folder + "/broken.yaml";
  io::writeTextFileAtomically(broken, "target_type: 'aprilgrid'\ntagCols: 6\ntagRows: 6\ntagSpacing: 0.3\n");
  expectRejected("--images " + t.folder + " --target " + broken + " --camchain " + t.camchain_yaml,
                 {broken, "tagSize"});
  // A folder without the IMU names the folder.
  fs::remove(t.folder + "/imu0.csv");
  expectRejected(tinyArguments(t), {t.folder, "holds no imu0.csv"});
}

}  // namespace
}  // namespace obscal::test
