#include "obscal/io/kalibr_camchain.h"

#include <algorithm>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "obscal/core/errors.h"
#include "obscal/io/atomic_file.h"
#include "obscal/io/decimal.h"
#include "obscal/io/input_error.h"
#include "obscal/io/printable_text.h"
#include "yaml_input.h"

namespace obscal::io {
namespace {

using detail::lineOf;
using detail::YamlMap;

// A standard YAML directive: OpenCV's FileStorage (which OpenVINS and VINS-Fusion read with) needs
// a "%YAML" first line, PyYAML (Kalibr) and yaml-cpp need a standard one.
constexpr const char* kCamchainHeader = "%YAML 1.1\n---\n";

std::string cameraKey(std::size_t index) { return "cam" + std::to_string(index); }

// Kalibr names the cameras of a chain cam0, cam1, ...
bool isCameraKey(const std::string& key) {
  return key.size() > 3 && key.compare(0, 3, "cam") == 0 && key.find_first_not_of("0123456789", 3) == std::string::npos;
}

// The camera entries cam0 .. camN-1; InputError for none, a gap, or an entry that is not a map.
std::vector<YamlMap> cameraEntries(const YAML::Node& root, const std::string& source) {
  std::vector<std::string> present;
  for (const auto& item : root) {
    if (item.first.IsScalar() && isCameraKey(item.first.Scalar())) present.push_back(item.first.Scalar());
  }
  if (present.empty()) {
    throw InputError(source, 0, "no camera: expected the entries cam0, cam1, ... of a Kalibr camchain");
  }
  std::vector<YamlMap> entries;
  for (std::size_t k = 0; k < present.size(); ++k) {
    const std::string key = cameraKey(k);
    const YAML::Node entry = root[key];
    if (!entry) {
      throw InputError(source, 0, "the cameras must be numbered cam0, cam1, ... without a gap: " + key + " is missing");
    }
    if (!entry.IsMap()) throw InputError(source, lineOf(entry), "'" + key + "' is not a map");
    entries.push_back({entry, source, key});
  }
  return entries;
}

SE3 rigidTransformAt(const YamlMap& map, const std::string& key) {
  const YAML::Node rows = map.required(key);
  if (!rows.IsSequence() || rows.size() != 4) {
    throw InputError(map.source, lineOf(rows), map.label(key) + " must be a 4x4 matrix: 4 rows of 4 numbers");
  }
  Eigen::Matrix4d T;
  for (std::size_t r = 0; r < 4; ++r) {
    const YAML::Node row = rows[r];
    if (!row.IsSequence() || row.size() != 4) {
      throw InputError(map.source, lineOf(row),
                       map.label(key) + " row " + std::to_string(r + 1) + " must be a list of 4 numbers");
    }
    for (std::size_t c = 0; c < 4; ++c) {
      T(static_cast<int>(r), static_cast<int>(c)) = detail::finiteNumber(map, row[c], key);
    }
  }
  try {
    return SE3::fromMatrix(T, kRigidTransformTolerance);
  } catch (const InvalidArgument& e) {
    throw InputError(map.source, lineOf(rows),
                     map.label(key) + " is not a rigid transform within " + formatRoundTripDouble(kRigidTransformTolerance) +
                         ": " + e.what());
  }
}

// T_cam_imu from T_cam_imu or T_imu_cam (OpenVINS), checked to agree when both are given.
std::optional<SE3> cameraFromImuAt(const YamlMap& map) {
  std::optional<SE3> T_cam_imu;
  if (map.node["T_cam_imu"]) T_cam_imu = rigidTransformAt(map, "T_cam_imu");
  if (!map.node["T_imu_cam"]) return T_cam_imu;
  const SE3 T_imu_cam = rigidTransformAt(map, "T_imu_cam");
  if (!T_cam_imu) return T_imu_cam.inverse();
  const double disagreement = ((*T_cam_imu * T_imu_cam).matrix() - Eigen::Matrix4d::Identity()).cwiseAbs().maxCoeff();
  if (disagreement > kRigidTransformTolerance) {
    throw InputError(map.source, lineOf(map.node["T_imu_cam"]),
                     map.label("T_imu_cam") + " is not the inverse of " + map.label("T_cam_imu") +
                         " (max |T_cam_imu T_imu_cam - I| = " + formatRoundTripDouble(disagreement) + ")");
  }
  return T_cam_imu;
}

std::string topicAt(const YamlMap& map) {
  const YAML::Node topic = detail::requiredScalar(map, "rostopic", "topic name");
  if (topic.Scalar().empty()) throw InputError(map.source, lineOf(topic), map.label("rostopic") + " must be a topic name");
  return topic.Scalar();
}

PinholeCamera pinholeAt(const YamlMap& map) {
  const YAML::Node model = detail::requiredScalar(map, "camera_model", "camera model name");
  if (model.Scalar() != "pinhole") {
    throw InputError(map.source, lineOf(model),
                     map.label("camera_model") + " " + quotedField(model.Scalar()) +
                         " is not supported (obscal reads 'pinhole' cameras)");
  }
  const std::vector<double> intrinsics = detail::numberSequence(map, "intrinsics", 4);
  const YAML::Node distortion = detail::requiredScalar(map, "distortion_model", "distortion model name");
  DistortionModel distortion_model = DistortionModel::kNone;
  try {
    distortion_model = parseDistortionModel(distortion.Scalar());
  } catch (const InvalidArgument&) {
    throw InputError(map.source, lineOf(distortion),
                     map.label("distortion_model") + " " + quotedField(distortion.Scalar()) +
                         " is not supported (supported: radtan, equidistant, none)");
  }
  const bool coefficients_given = static_cast<bool>(map.node["distortion_coeffs"]);
  const std::vector<double> coefficients =
      coefficients_given || distortion_model != DistortionModel::kNone ? detail::numberSequence(map, "distortion_coeffs")
                                                                       : std::vector<double>{};
  try {
    return PinholeCamera(distortion_model, intrinsics, coefficients);
  } catch (const InvalidArgument& e) {
    // The camera names its field ("intrinsics", "distortion_coeffs"): report it at that key's line.
    const std::string what = e.what();
    const char* key = what.find("distortion_coeffs") != std::string::npos ? "distortion_coeffs" : "intrinsics";
    throw InputError(map.source, lineOf(map.node[key]), map.label(key) + ": " + what);
  }
}

KalibrCamera cameraOf(const YamlMap& map, std::size_t index, std::size_t count) {
  const PinholeCamera camera = pinholeAt(map);
  const std::vector<int> resolution = detail::integerSequence(map, "resolution", 2);
  for (const int side : resolution) {
    if (side < 1 || side > kMaxImageSide) {
      throw InputError(map.source, lineOf(map.node["resolution"]),
                       map.label("resolution") + " sides must be in [1, " + std::to_string(kMaxImageSide) + "] pixels");
    }
  }
  KalibrCamera out(map.entry, camera, resolution[0], resolution[1]);
  const Eigen::Vector4d& k = out.camera.intrinsics();
  if (k(2) < 0.0 || k(2) > out.width || k(3) < 0.0 || k(3) > out.height) {
    throw InputError(map.source, lineOf(map.node["intrinsics"]),
                     map.label("intrinsics") + ": the principal point (" + formatRoundTripDouble(k(2)) + ", " +
                         formatRoundTripDouble(k(3)) + ") lies outside the image of " + map.label("resolution") + " [" +
                         std::to_string(out.width) + ", " + std::to_string(out.height) +
                         "]: intrinsics for another resolution?");
  }
  out.T_cam_imu = cameraFromImuAt(map);
  if (map.node["T_cn_cnm1"]) {
    if (index == 0) {
      throw InputError(map.source, lineOf(map.node["T_cn_cnm1"]), map.label("T_cn_cnm1") + ": cam0 has no previous camera");
    }
    out.T_cn_cnm1 = rigidTransformAt(map, "T_cn_cnm1");
  }
  if (const YAML::Node shift = map.node["timeshift_cam_imu"]) {
    out.timeshift_cam_imu_s = detail::finiteNumber(map, shift, "timeshift_cam_imu");
  }
  if (map.node["rostopic"]) out.rostopic = topicAt(map);
  if (map.node["cam_overlaps"]) {
    out.cam_overlaps = detail::integerSequence(map, "cam_overlaps");
    for (const int other : out.cam_overlaps) {
      if (other < 0 || static_cast<std::size_t>(other) >= count || static_cast<std::size_t>(other) == index) {
        throw InputError(map.source, lineOf(map.node["cam_overlaps"]),
                         map.label("cam_overlaps") + " names camera " + std::to_string(other) +
                             ", not another camera of the chain (cam0 .. " + cameraKey(count - 1) + ")");
      }
    }
  }
  return out;
}

// A rostopic as YAML text: plain when it is an ordinary topic name, otherwise single-quoted.
std::string yamlTopic(const std::string& topic) {
  if (topic.empty() || printableText(topic) != topic || topic.find_first_of("\t\n\r") != std::string::npos) {
    throw InvalidArgument("camchain writer: rostopic " + quotedField(topic) + " is empty or holds control characters");
  }
  const bool plain = topic.front() == '/' && topic.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                                                      "0123456789_/~.-") == std::string::npos;
  if (plain) return topic;
  std::string quoted = "'";
  for (const char c : topic) quoted += c == '\'' ? std::string("''") : std::string(1, c);
  return quoted + "'";
}

void writeList(std::ostream& out, const Eigen::VectorXd& values) {
  out << "[";
  for (Eigen::Index k = 0; k < values.size(); ++k) out << (k ? ", " : "") << formatRoundTripDouble(values(k));
  out << "]";
}

void writeMatrix(std::ostream& out, const char* key, const SE3& T) {
  out << "  " << key << ":\n";
  const Eigen::Matrix4d M = T.matrix();
  for (int r = 0; r < 4; ++r) {
    out << "    - ";
    writeList(out, M.row(r).transpose());
    out << "\n";
  }
}

}  // namespace

std::vector<KalibrCamera> parseKalibrCamchain(const std::string& text, const std::string& source) {
  const YAML::Node root = detail::parseYamlText(text, source);
  if (!root.IsMap()) throw InputError(source, 0, "expected a YAML map of cameras cam0, cam1, ... (Kalibr camchain)");
  // Every node is tested (defined, scalar, sequence) before it is read; the catch keeps the contract
  // (InputError only) should yaml-cpp throw where that is not expected.
  try {
    const std::vector<YamlMap> entries = cameraEntries(root, source);
    std::vector<KalibrCamera> cameras;
    for (std::size_t k = 0; k < entries.size(); ++k) cameras.push_back(cameraOf(entries[k], k, entries.size()));
    return cameras;
  } catch (const YAML::Exception& e) {
    throw InputError(source, 0, "unexpected YAML structure: " + printableText(e.msg));
  }
}

std::vector<KalibrCamera> readKalibrCamchain(const std::string& path) {
  return parseKalibrCamchain(detail::readWholeFile(path), path);
}

KalibrCamera calibratedImucamCamera(const KalibrCamera& input, const SE3& T_imu_cam, double timeshift_cam_imu_s,
                                    const std::string& rostopic) {
  KalibrCamera camera = input;
  camera.name = "cam0";
  camera.T_cam_imu = T_imu_cam.inverse();
  camera.timeshift_cam_imu_s = timeshift_cam_imu_s;
  camera.rostopic = rostopic;
  camera.T_cn_cnm1.reset();
  camera.cam_overlaps.clear();
  return camera;
}

std::string kalibrCamchainImucamText(const std::vector<KalibrCamera>& cameras) {
  if (cameras.empty()) throw InvalidArgument("camchain writer: no camera to write");
  std::ostringstream out;
  out << kCamchainHeader;
  for (std::size_t k = 0; k < cameras.size(); ++k) {
    const KalibrCamera& c = cameras[k];
    if (c.name != cameraKey(k)) {
      throw InvalidArgument("camchain writer: camera " + std::to_string(k) + " is named " + quotedField(c.name) +
                            ", expected " + cameraKey(k));
    }
    out << c.name << ":\n";
    if (c.T_cam_imu) writeMatrix(out, "T_cam_imu", *c.T_cam_imu);
    if (k > 0) {
      const KalibrCamera& previous = cameras[k - 1];
      if (c.T_cn_cnm1) {
        writeMatrix(out, "T_cn_cnm1", *c.T_cn_cnm1);
      } else if (c.T_cam_imu && previous.T_cam_imu) {
        writeMatrix(out, "T_cn_cnm1", *c.T_cam_imu * previous.T_cam_imu->inverse());
      }
    }
    out << "  cam_overlaps: [";
    for (std::size_t o = 0; o < c.cam_overlaps.size(); ++o) out << (o ? ", " : "") << c.cam_overlaps[o];
    out << "]\n";
    out << "  camera_model: pinhole\n";
    out << "  distortion_coeffs: ";
    writeList(out, c.camera.distortionCoeffs());
    out << "\n  distortion_model: " << kalibrName(c.camera.model()) << "\n";
    out << "  intrinsics: ";
    writeList(out, c.camera.intrinsics());
    out << "\n  resolution: [" << c.width << ", " << c.height << "]\n";
    if (c.rostopic) out << "  rostopic: " << yamlTopic(*c.rostopic) << "\n";
    if (c.timeshift_cam_imu_s) out << "  timeshift_cam_imu: " << formatRoundTripDouble(*c.timeshift_cam_imu_s) << "\n";
  }
  return out.str();
}

void writeKalibrCamchainImucam(const std::string& path, const std::vector<KalibrCamera>& cameras) {
  writeTextFileAtomically(path, kalibrCamchainImucamText(cameras));
}

}  // namespace obscal::io
