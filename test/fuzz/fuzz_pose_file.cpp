// libFuzzer target: the trajectory and IMU file readers (obscal/io/pose_files.h, imu_files.h). Built
// once per format (OBSCAL_FUZZ_FORMAT: TUM, EuRoC CSV, hand-eye CSV, positions, or EuRoC IMU CSV).
// The property: every input is
// either read or refused with obscal::InputError (an obscal::InvalidArgument); any other exception,
// a crash, a sanitizer finding or a result that breaks the readers' contract (unsorted stamps,
// non-finite values, implausible stamps) is a bug.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "fuzz_input_file.h"
#include "obscal/io/imu_files.h"
#include "obscal/io/pose_files.h"

namespace {

template <typename Samples>
void checkContract(const Samples& samples) {
  for (std::size_t k = 0; k < samples.size(); ++k) {
    if (!obscal::isPlausibleStamp(samples[k].t_ns)) std::abort();
    if (k > 0 && samples[k].t_ns <= samples[k - 1].t_ns) std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace obscal::io;
  const std::string path = obscal::fuzz::writeInputFile(data, size, ".txt");
  for (const bool skip : {false, true}) {
    ReadOptions options;
    options.skip_invalid_lines = skip;
    try {
#if OBSCAL_FUZZ_FORMAT == 4
      const auto readings = readImuFile(path, options);
      checkContract(readings);
      for (const auto& r : readings) {
        if (!r.gyro.allFinite() || !r.accel.allFinite()) std::abort();
      }
#elif OBSCAL_FUZZ_FORMAT == 3
      const auto positions = readPositionFile(path, PositionFileFormat::kAuto, options);
      checkContract(positions);
      for (const auto& p : positions) {
        if (!p.r.allFinite() || p.r.cwiseAbs().maxCoeff() > kMaxCoordinateM) std::abort();
      }
#else
      constexpr PoseFileFormat kFormats[] = {PoseFileFormat::kTum, PoseFileFormat::kEurocCsv, PoseFileFormat::kHandEyeCsv};
      for (const PoseFileFormat format : {kFormats[OBSCAL_FUZZ_FORMAT], PoseFileFormat::kAuto}) {
        const auto poses = readPoseFile(path, format, options);
        checkContract(poses);
        for (const auto& p : poses) {
          if (!p.T_ab.translation().allFinite() || p.T_ab.translation().cwiseAbs().maxCoeff() > kMaxCoordinateM) std::abort();
        }
      }
#endif
    } catch (const obscal::InvalidArgument&) {
      // refused with a message: the expected outcome for bad input
    }
  }
  return 0;
}
