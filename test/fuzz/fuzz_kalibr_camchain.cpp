// libFuzzer target: the Kalibr camchain reader and the camchain-imucam writer
// (obscal/io/kalibr_camchain.h). The property: every input is either read, as cameras cam0, cam1,
// ... with a resolution in range, the principal point in the image and rigid transforms, which
// the writer writes and the reader reads back with the same intrinsics, distortion, resolution and
// time shift, or refused with obscal::io::InputError. The writer may refuse (InvalidArgument) only
// a rostopic with control characters. Any other exception, a crash or a sanitizer finding is a bug.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "fuzz_input_file.h"
#include "obscal/io/input_error.h"
#include "obscal/io/kalibr_camchain.h"
#include "obscal/io/printable_text.h"

namespace {

using obscal::io::KalibrCamera;

bool valid(const KalibrCamera& c, std::size_t index) {
  const Eigen::Vector4d& k = c.camera.intrinsics();
  const bool rigid = !c.T_cam_imu ||
                     (c.T_cam_imu->rotation().matrix().transpose() * c.T_cam_imu->rotation().matrix() -
                      Eigen::Matrix3d::Identity())
                             .cwiseAbs()
                             .maxCoeff() < 1e-9;
  return c.name == "cam" + std::to_string(index) && c.width >= 1 && c.height >= 1 &&
         c.width <= obscal::io::kMaxImageSide && c.height <= obscal::io::kMaxImageSide && k.allFinite() && k(0) > 0.0 &&
         k(1) > 0.0 && k(2) >= 0.0 && k(2) <= c.width && k(3) >= 0.0 && k(3) <= c.height && rigid &&
         (!c.timeshift_cam_imu_s || std::isfinite(*c.timeshift_cam_imu_s)) && (!c.rostopic || !c.rostopic->empty());
}

bool sameCamera(const KalibrCamera& a, const KalibrCamera& b) {
  return a.name == b.name && a.camera.model() == b.camera.model() && a.camera.intrinsics() == b.camera.intrinsics() &&
         a.camera.distortionCoeffs() == b.camera.distortionCoeffs() && a.width == b.width && a.height == b.height &&
         a.timeshift_cam_imu_s == b.timeshift_cam_imu_s && a.rostopic == b.rostopic && a.cam_overlaps == b.cam_overlaps &&
         a.T_cam_imu.has_value() == b.T_cam_imu.has_value();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace obscal::io;
  const std::string path = obscal::fuzz::writeInputFile(data, size, ".yaml");
  std::vector<KalibrCamera> cameras;
  try {
    cameras = readKalibrCamchain(path);
  } catch (const InputError&) {
    return 0;  // refused with a message naming the file: the expected outcome for bad input
  }
  for (std::size_t k = 0; k < cameras.size(); ++k) {
    if (!valid(cameras[k], k)) std::abort();
  }
  std::string text;
  try {
    text = kalibrCamchainImucamText(cameras);
  } catch (const obscal::InvalidArgument&) {
    bool unprintable_topic = false;
    for (const KalibrCamera& c : cameras) unprintable_topic |= c.rostopic && printableText(*c.rostopic) != *c.rostopic;
    if (!unprintable_topic) std::abort();
    return 0;
  }
  const std::vector<KalibrCamera> read = parseKalibrCamchain(text, "written");  // must not throw
  if (read.size() != cameras.size()) std::abort();
  for (std::size_t k = 0; k < read.size(); ++k) {
    if (!sameCamera(read[k], cameras[k])) std::abort();
  }
  return 0;
}
