// The Kalibr camchain reader on the files OpenVINS ships (../shared/data/kalibr_configs: EuRoC's
// chain with T_imu_cam, rpng_plane's with T_cam_imu and a time shift), on broken files (each error
// names the file, the line and the key), and the camchain-imucam writer's round trip.
#include "obscal/io/kalibr_camchain.h"

#include <cmath>
#include <filesystem>
#include <random>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <yaml-cpp/yaml.h>

#include "reader_test_helpers.h"
#include "shared_data.h"
#include "unique_temp_path.h"

namespace obscal::io {
namespace {

using test::inputErrorOf;
using test::withLine;

const std::string kData = obscal::test::sharedDataDir();

Eigen::Matrix4d matrixOf(std::initializer_list<double> rows) {
  Eigen::Matrix4d M;
  auto it = rows.begin();
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) M(r, c) = *it++;
  }
  return M;
}

std::string errorOfText(const std::string& text) {
  return inputErrorOf([&] { parseKalibrCamchain(text, "camchain.yaml"); });
}

// One radtan camera in Kalibr's camchain-imucam layout; lines 2-6 T_cam_imu, 11 intrinsics.
const char* const kChain =
    "cam0:\n"
    "  T_cam_imu:\n"
    "  - [0.0, -1.0, 0.0, 0.1]\n"
    "  - [1.0, 0.0, 0.0, -0.2]\n"
    "  - [0.0, 0.0, 1.0, 0.3]\n"
    "  - [0.0, 0.0, 0.0, 1.0]\n"
    "  cam_overlaps: []\n"
    "  camera_model: pinhole\n"
    "  distortion_coeffs: [-0.28, 0.07, 0.0002, 1.8e-05]\n"
    "  distortion_model: radtan\n"
    "  intrinsics: [458.654, 457.296, 367.215, 248.375]\n"
    "  resolution: [752, 480]\n"
    "  rostopic: /cam0/image_raw\n"
    "  timeshift_cam_imu: -0.0016\n";


TEST(KalibrCamchainTest, ReadsTheEurocImucamChainOfOpenVins) {
  const std::string path = kData + "/kalibr_configs/euroc_kalibr_imucam_chain.yaml";
  OBSCAL_REQUIRE_SHARED_FILE(path);
  const std::vector<KalibrCamera> chain = readKalibrCamchain(path);
  ASSERT_EQ(chain.size(), 2u);
  const KalibrCamera& cam0 = chain[0];
  EXPECT_EQ(cam0.name, "cam0");
  EXPECT_EQ(cam0.camera.model(), DistortionModel::kRadTan);
  EXPECT_EQ(cam0.camera.intrinsics(), Eigen::Vector4d(458.654, 457.296, 367.215, 248.375));
  EXPECT_EQ(cam0.camera.distortionCoeffs(), Eigen::Vector4d(-0.28340811, 0.07395907, 0.00019359, 1.76187114e-05));
  EXPECT_EQ(cam0.width, 752);
  EXPECT_EQ(cam0.height, 480);
  EXPECT_EQ(cam0.rostopic.value_or(""), "/cam0/image_raw");
  EXPECT_EQ(cam0.cam_overlaps, std::vector<int>{1});
  EXPECT_FALSE(cam0.timeshift_cam_imu_s.has_value());
  // The file gives T_imu_cam (OpenVINS' key); T_cam_imu is its inverse.
  const Eigen::Matrix4d T_imu_cam0 =
      matrixOf({0.0148655429818, -0.999880929698, 0.00414029679422, -0.0216401454975,  //
                0.999557249008, 0.0149672133247, 0.025715529948, -0.064676986768,      //
                -0.0257744366974, 0.00375618835797, 0.999660727178, 0.00981073058949,  //
                0.0, 0.0, 0.0, 1.0});
  ASSERT_TRUE(cam0.T_cam_imu.has_value());
  EXPECT_LT((cam0.T_cam_imu->inverse().matrix() - T_imu_cam0).cwiseAbs().maxCoeff(), 1e-10);
  const KalibrCamera& cam1 = chain[1];
  EXPECT_EQ(cam1.camera.intrinsics(), Eigen::Vector4d(457.587, 456.134, 379.999, 255.238));
  EXPECT_EQ(cam1.camera.distortionCoeffs(), Eigen::Vector4d(-0.28368365, 0.07451284, -0.00010473, -3.55590700e-05));
  EXPECT_EQ(cam1.rostopic.value_or(""), "/cam1/image_raw");
  EXPECT_EQ(cam1.cam_overlaps, std::vector<int>{0});
  ASSERT_TRUE(cam1.T_cam_imu.has_value());
  EXPECT_NEAR(cam1.T_cam_imu->inverse().translation().y(), 0.0453689425024, 1e-12);
  // EuRoC's stereo baseline: about 11 cm between the two cameras.
  EXPECT_NEAR((*cam1.T_cam_imu * cam0.T_cam_imu->inverse()).translation().norm(), 0.110, 0.001);
}

TEST(KalibrCamchainTest, ReadsTheRpngPlaneImucamChainWithItsTimeShift) {
  const std::string path = kData + "/kalibr_configs/rpng_plane_kalibr_imucam_chain.yaml";
  OBSCAL_REQUIRE_SHARED_FILE(path);
  const std::vector<KalibrCamera> chain = readKalibrCamchain(path);
  ASSERT_EQ(chain.size(), 1u);
  const KalibrCamera& cam = chain[0];
  EXPECT_EQ(cam.camera.intrinsics(),
            Eigen::Vector4d(416.85223429743274, 414.92069080087543, 421.02459311003213, 237.76180565241077));
  EXPECT_EQ(cam.camera.distortionCoeffs(), Eigen::Vector4d(-0.045761895748285604, 0.03423951132164367,
                                                           -0.00040139057556727315, 0.000431371425853453));
  EXPECT_EQ(cam.width, 848);
  EXPECT_EQ(cam.height, 480);
  EXPECT_EQ(cam.timeshift_cam_imu_s.value_or(0.0), 0.002524377913673846);
  EXPECT_EQ(cam.rostopic.value_or(""), "/d455/color/image_raw");
  EXPECT_TRUE(cam.cam_overlaps.empty());
  const Eigen::Matrix4d T_cam_imu =
      matrixOf({0.9999654398038452, 0.007342326779113337, -0.003899927610975742, -0.027534314618518095,      //
                -0.0073452195116216765, 0.9999727585590525, -0.0007279355223411334, -0.0030587146933711722,  //
                0.0038944766308488753, 0.0007565561891287445, 0.9999921303062861, -0.023605118842939803,     //
                0.0, 0.0, 0.0, 1.0});
  ASSERT_TRUE(cam.T_cam_imu.has_value());
  EXPECT_LT((cam.T_cam_imu->matrix() - T_cam_imu).cwiseAbs().maxCoeff(), 1e-12);
}

SE3 randomPose(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  SE3::Tangent xi;
  for (int k = 0; k < 6; ++k) xi(k) = n(rng);
  return SE3::Exp(0.3 * xi);
}

TEST(KalibrCamchainTest, WriterRoundTripsEveryNumber) {
  std::mt19937 rng(14);
  std::vector<KalibrCamera> chain;
  chain.emplace_back("cam0", PinholeCamera(DistortionModel::kRadTan, {458.654, 457.296, 0.1 + 367.2, 248.375},
                                           {-0.28340811, 0.07395907, 0.00019359, 1.76187114e-05, 1.0 / 3.0}),
                     752, 480);
  chain.emplace_back("cam1", PinholeCamera(DistortionModel::kEquidistant, {190.97847715128717, 190.9733070521226,
                                                                           254.93170605935475, 256.8974428996504},
                                           {0.0034823894022493434, 0.0007150348452162257, -0.0020532361418706202,
                                            0.00020293673591811182}),
                     512, 512);
  chain.emplace_back("cam2", PinholeCamera(DistortionModel::kNone, {500.0, 500.0, 320.0, 240.0}, {}), 640, 480);
  chain[0].T_cam_imu = randomPose(rng);
  chain[0].timeshift_cam_imu_s = 0.002524377913673846;
  chain[0].rostopic = "/cam0/image_raw";
  chain[0].cam_overlaps = {1};
  chain[1].T_cam_imu = randomPose(rng);
  chain[1].timeshift_cam_imu_s = -1e-7;
  chain[1].rostopic = "cam1 image";  // not a plain topic name: written quoted
  chain[1].cam_overlaps = {0};
  const std::string path = obscal::test::uniqueTempPath("camchain-imucam.yaml");
  writeKalibrCamchainImucam(path, chain);

  // The file's numbers, as any YAML reader sees them, are exactly the ones written.
  const YAML::Node file = YAML::LoadFile(path);
  for (std::size_t k = 0; k < 2; ++k) {
    const YAML::Node cam = file["cam" + std::to_string(k)];
    const Eigen::Matrix4d T = chain[k].T_cam_imu->matrix();
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c) EXPECT_EQ(cam["T_cam_imu"][r][c].as<double>(), T(r, c));
    }
    EXPECT_EQ(cam["timeshift_cam_imu"].as<double>(), *chain[k].timeshift_cam_imu_s);
    EXPECT_EQ(cam["camera_model"].as<std::string>(), "pinhole");
    for (int i = 0; i < 4; ++i) EXPECT_EQ(cam["intrinsics"][i].as<double>(), chain[k].camera.intrinsics()(i));
  }
  EXPECT_EQ(file["cam1"]["rostopic"].as<std::string>(), "cam1 image");
  EXPECT_FALSE(file["cam0"]["T_cn_cnm1"]);
  EXPECT_TRUE(file["cam1"]["T_cn_cnm1"]);
  EXPECT_FALSE(file["cam2"]["T_cam_imu"]);

  // Our reader gives the same cameras: intrinsics, distortion, resolution, shift exactly; the
  // transforms to the rounding of the projection onto SO(3).
  const std::vector<KalibrCamera> read = readKalibrCamchain(path);
  ASSERT_EQ(read.size(), chain.size());
  for (std::size_t k = 0; k < chain.size(); ++k) {
    SCOPED_TRACE(chain[k].name);
    EXPECT_EQ(read[k].name, chain[k].name);
    EXPECT_EQ(read[k].camera.model(), chain[k].camera.model());
    EXPECT_EQ(read[k].camera.intrinsics(), chain[k].camera.intrinsics());
    EXPECT_EQ(read[k].camera.distortionCoeffs(), chain[k].camera.distortionCoeffs());
    EXPECT_EQ(read[k].width, chain[k].width);
    EXPECT_EQ(read[k].height, chain[k].height);
    EXPECT_EQ(read[k].timeshift_cam_imu_s, chain[k].timeshift_cam_imu_s);
    EXPECT_EQ(read[k].rostopic, chain[k].rostopic);
    EXPECT_EQ(read[k].cam_overlaps, chain[k].cam_overlaps);
    ASSERT_EQ(read[k].T_cam_imu.has_value(), chain[k].T_cam_imu.has_value());
    if (chain[k].T_cam_imu) {
      EXPECT_LT((read[k].T_cam_imu->matrix() - chain[k].T_cam_imu->matrix()).cwiseAbs().maxCoeff(), 1e-15);
    }
    // A point projects to the same pixel through the camera read back.
    const Eigen::Vector3d p_c(0.3, -0.2, 2.0);
    EXPECT_EQ(*read[k].camera.project(p_c), *chain[k].camera.project(p_c));
  }
  // T_cn_cnm1 of cam1 is derived from the two T_cam_imu: camera 1 <- camera 0.
  ASSERT_TRUE(read[1].T_cn_cnm1.has_value());
  const SE3 expected = *chain[1].T_cam_imu * chain[0].T_cam_imu->inverse();
  EXPECT_LT((read[1].T_cn_cnm1->matrix() - expected.matrix()).cwiseAbs().maxCoeff(), 1e-14);
  std::filesystem::remove(path);
}

// A calibration's result keeps the input's lens, names itself cam0 and holds the inverse of T_imu_cam.
TEST(KalibrCamchainTest, CalibratedEntryKeepsTheLensAndInvertsTheExtrinsic) {
  std::mt19937 rng(15);
  KalibrCamera input("cam1", PinholeCamera(DistortionModel::kRadTan, {458.654, 457.296, 367.215, 248.375},
                                           {-0.28340811, 0.07395907, 0.00019359, 1.76187114e-05}),
                     752, 480);
  input.T_cn_cnm1 = randomPose(rng);
  input.cam_overlaps = {0};
  const SE3 T_imu_cam = randomPose(rng);
  const KalibrCamera out = calibratedImucamCamera(input, T_imu_cam, 0.0125, "/cam1/image_raw");
  EXPECT_EQ(out.name, "cam0");
  EXPECT_EQ(out.camera.intrinsics(), input.camera.intrinsics());
  EXPECT_EQ(out.camera.distortionCoeffs(), input.camera.distortionCoeffs());
  EXPECT_EQ(out.width, 752);
  ASSERT_TRUE(out.T_cam_imu.has_value());
  EXPECT_LT(((*out.T_cam_imu * T_imu_cam).translation()).norm(), 1e-12);
  EXPECT_LT((*out.T_cam_imu * T_imu_cam).rotation().Log().norm(), 1e-12);
  EXPECT_EQ(out.timeshift_cam_imu_s, 0.0125);
  EXPECT_EQ(out.rostopic, "/cam1/image_raw");
  EXPECT_FALSE(out.T_cn_cnm1.has_value());
  EXPECT_TRUE(out.cam_overlaps.empty());
}

TEST(KalibrCamchainTest, WriterKeepsKalibrsKeysAndLayout) {
  const std::vector<KalibrCamera> chain = parseKalibrCamchain(kChain, "camchain.yaml");
  const std::string text = kalibrCamchainImucamText(chain);
  // Kalibr's layout: the keys in its (sorted) order, T_cam_imu as 4 rows of 4, floats with a '.'.
  const std::string expected =
      "%YAML 1.1\n"
      "---\n"
      "cam0:\n"
      "  T_cam_imu:\n"
      "    - [0.0, -1.0, 0.0, 0.1]\n"
      "    - [1.0, 0.0, 0.0, -0.2]\n"
      "    - [0.0, 0.0, 1.0, 0.3]\n"
      "    - [0.0, 0.0, 0.0, 1.0]\n"
      "  cam_overlaps: []\n"
      "  camera_model: pinhole\n"
      "  distortion_coeffs: [-0.28, 0.07, 0.0002, 1.8e-05]\n"
      "  distortion_model: radtan\n"
      "  intrinsics: [458.654, 457.296, 367.215, 248.375]\n"
      "  resolution: [752, 480]\n"
      "  rostopic: /cam0/image_raw\n"
      "  timeshift_cam_imu: -0.0016\n";
  EXPECT_EQ(text, expected);
  EXPECT_THROW(kalibrCamchainImucamText({}), InvalidArgument);
  std::vector<KalibrCamera> misnamed = chain;
  misnamed[0].name = "left";
  EXPECT_THROW(kalibrCamchainImucamText(misnamed), InvalidArgument);
}

// OpenVINS and VINS-Fusion read their YAML with OpenCV's FileStorage, which is stricter than
// yaml-cpp: the written file must open there and give the same numbers.
TEST(KalibrCamchainTest, OpenCvFileStorageReadsTheWrittenFile) {
  std::vector<KalibrCamera> chain = parseKalibrCamchain(kChain, "camchain.yaml");
  chain.push_back(chain.front());
  chain[1].name = "cam1";
  chain[1].T_cam_imu = SE3(SO3::Exp(Eigen::Vector3d(0.1, -0.2, 0.3)), Eigen::Vector3d(0.11, 0.0, 0.0)) * *chain[0].T_cam_imu;
  const std::string path = obscal::test::uniqueTempPath("camchain-opencv.yaml");
  writeKalibrCamchainImucam(path, chain);
  cv::FileStorage fs(path, cv::FileStorage::READ);
  ASSERT_TRUE(fs.isOpened());
  for (int k = 0; k < 2; ++k) {
    const cv::FileNode cam = fs["cam" + std::to_string(k)];
    EXPECT_EQ(static_cast<std::string>(cam["camera_model"]), "pinhole");
    EXPECT_EQ(static_cast<std::string>(cam["distortion_model"]), "radtan");
    EXPECT_EQ(static_cast<std::string>(cam["rostopic"]), "/cam0/image_raw");
    EXPECT_EQ(static_cast<double>(cam["timeshift_cam_imu"]), -0.0016);
    EXPECT_EQ(static_cast<int>(cam["resolution"][0]), 752);
    for (int i = 0; i < 4; ++i) EXPECT_EQ(static_cast<double>(cam["intrinsics"][i]), chain[0].camera.intrinsics()(i));
    for (int i = 0; i < 4; ++i) {
      EXPECT_EQ(static_cast<double>(cam["distortion_coeffs"][i]), chain[0].camera.distortionCoeffs()(i));
    }
    const Eigen::Matrix4d T = chain[static_cast<std::size_t>(k)].T_cam_imu->matrix();
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c) EXPECT_EQ(static_cast<double>(cam["T_cam_imu"][r][c]), T(r, c));
    }
  }
  fs.release();
  std::filesystem::remove(path);
}

TEST(KalibrCamchainTest, AcceptsOpenVinsHeaderAndTheirInverseTransform) {
  const std::vector<KalibrCamera> plain = parseKalibrCamchain(kChain, "c");
  const std::string inverse =
      withLine(withLine(withLine(withLine(withLine(kChain, "T_cam_imu", "  T_imu_cam:"), "  - [0.0, -1.0", "  - [0.0, 1.0, 0.0, 0.2]"),
                                 "  - [1.0, 0.0", "  - [-1.0, 0.0, 0.0, 0.1]"),
                        "  - [0.0, 0.0, 1.0", "  - [0.0, 0.0, 1.0, -0.3]"),
               "  - [0.0, 0.0, 0.0", "  - [0.0, 0.0, 0.0, 1.0]");
  const std::vector<KalibrCamera> read = parseKalibrCamchain("%YAML:1.0\n" + inverse, "c");
  EXPECT_LT((read[0].T_cam_imu->matrix() - plain[0].T_cam_imu->matrix()).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(KalibrCamchainTest, ErrorsNameTheFileTheLineAndTheKey) {
  struct Case {
    std::string text;
    std::string expected;
  };
  const std::string chain = kChain;
  for (const Case& c : {
           Case{withLine(chain, "camera_model", "  camera_model: omni"),
                "camchain.yaml:8: 'cam0.camera_model' 'omni' is not supported (obscal reads 'pinhole' cameras)"},
           Case{withLine(chain, "distortion_model", "  distortion_model: fov"),
                "camchain.yaml:10: 'cam0.distortion_model' 'fov' is not supported (supported: radtan, equidistant, none)"},
           Case{withLine(chain, "distortion_coeffs", "  distortion_coeffs: [-0.28, 0.07, 0.0002]"),
                "camchain.yaml:9: 'cam0.distortion_coeffs': "},
           Case{withLine(chain, "intrinsics", "  intrinsics: [458.654, 457.296, 367.215]"),
                "camchain.yaml:11: 'cam0.intrinsics' must hold 4 numbers, holds 3"},
           Case{withLine(chain, "intrinsics", "  intrinsics: [-458.654, 457.296, 367.215, 248.375]"),
                "camchain.yaml:11: 'cam0.intrinsics': "},
           Case{withLine(chain, "intrinsics", "  intrinsics: [458.654, 457.296, 967.215, 248.375]"),
                "camchain.yaml:11: 'cam0.intrinsics': the principal point (967.215, 248.375) lies outside the image of "
                "'cam0.resolution' [752, 480]"},
           Case{withLine(chain, "resolution", "  resolution: [752.5, 480]"),
                "camchain.yaml:12: 'cam0.resolution' is '752.5', not an integer"},
           Case{withLine(chain, "resolution", "  resolution: [0, 480]"), "camchain.yaml:12: 'cam0.resolution' sides must be in"},
           Case{withLine(chain, "intrinsics", ""), "camchain.yaml:2: missing key 'cam0.intrinsics'"},
           Case{withLine(chain, "camera_model", ""), "camchain.yaml:2: missing key 'cam0.camera_model'"},
           Case{withLine(chain, "  - [0.0, -1.0", "  - [0.0, -2.0, 0.0, 0.1]"),
                "camchain.yaml:3: 'cam0.T_cam_imu' is not a rigid transform within 0.001: "},
           Case{withLine(chain, "  - [0.0, 0.0, 0.0", "  - [0.0, 0.0, 0.5, 1.0]"),
                "camchain.yaml:3: 'cam0.T_cam_imu' is not a rigid transform"},
           Case{withLine(chain, "  - [0.0, 0.0, 0.0", ""), "camchain.yaml:3: 'cam0.T_cam_imu' must be a 4x4 matrix"},
           Case{withLine(chain, "  - [0.0, 0.0, 1.0", "  - [0.0, 0.0, 1.0]"),
                "camchain.yaml:5: 'cam0.T_cam_imu' row 3 must be a list of 4 numbers"},
           Case{withLine(chain, "  - [0.0, 0.0, 1.0", "  - [0.0, 0.0, 1.0, .nan]"),
                "camchain.yaml:5: 'cam0.T_cam_imu' is '.nan', not a finite number"},
           Case{chain + "  T_imu_cam:\n  - [1.0, 0.0, 0.0, 0.0]\n  - [0.0, 1.0, 0.0, 0.0]\n  - [0.0, 0.0, 1.0, 0.0]\n"
                        "  - [0.0, 0.0, 0.0, 1.0]\n",
                "camchain.yaml:16: 'cam0.T_imu_cam' is not the inverse of 'cam0.T_cam_imu'"},
           Case{withLine(chain, "timeshift_cam_imu", "  timeshift_cam_imu: soon"),
                "camchain.yaml:14: 'cam0.timeshift_cam_imu' is 'soon', not a finite number"},
           Case{withLine(chain, "rostopic", "  rostopic: [a]"), "camchain.yaml:13: 'cam0.rostopic' must be a topic name"},
           Case{withLine(chain, "cam_overlaps", "  cam_overlaps: [0]"),
                "camchain.yaml:7: 'cam0.cam_overlaps' names camera 0, not another camera of the chain (cam0 .. cam0)"},
           Case{chain + "cam2:\n  camera_model: pinhole\n",
                "camchain.yaml: the cameras must be numbered cam0, cam1, ... without a gap: cam1 is missing"},
           Case{"cam0: pinhole\n", "camchain.yaml:1: 'cam0' is not a map"},
           Case{"imu0:\n  update_rate: 200.0\n", "camchain.yaml: no camera: expected the entries cam0, cam1, ..."},
           Case{"cam0:\n  intrinsics: [1, 2\n", "camchain.yaml:3: not valid YAML"},
           Case{"- cam0\n", "camchain.yaml: expected a YAML map of cameras"},
       }) {
    const std::string e = errorOfText(c.text);
    EXPECT_NE(e.find(c.expected), std::string::npos) << "expected '" << c.expected << "' in: " << e;
  }
}

// Every prefix of a valid two-camera file (a file cut short by a full disk or a copy) is read or
// refused with InputError, never another exception.
TEST(KalibrCamchainTest, EveryTruncationIsReadOrRefused) {
  std::vector<KalibrCamera> chain = parseKalibrCamchain(kChain, "camchain.yaml");
  chain.push_back(chain.front());
  chain[1].name = "cam1";
  chain[1].cam_overlaps = {0};
  const std::string text = kalibrCamchainImucamText(chain);
  std::size_t read = 0;
  for (std::size_t n = 0; n <= text.size(); ++n) {
    try {
      parseKalibrCamchain(text.substr(0, n), "cut.yaml");
      ++read;
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("cut.yaml", 0), 0u) << e.what();
    }
  }
  EXPECT_GE(read, 1u);  // the whole file, at least
}

TEST(KalibrCamchainTest, MissingFileAndDirectoryAreNamed) {
  EXPECT_NE(inputErrorOf([] { readKalibrCamchain("/nonexistent/camchain.yaml"); }).find("/nonexistent/camchain.yaml: cannot open"),
            std::string::npos);
  EXPECT_NE(inputErrorOf([] { readKalibrCamchain(::testing::TempDir()); }).find("is a directory"), std::string::npos);
}

}  // namespace
}  // namespace obscal::io
