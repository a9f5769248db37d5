// libFuzzer target: the Kalibr target file reader and writer (obscal/io/kalibr_target_config.h).
// The property: every input is either read, as a valid AprilGrid or checkerboard within the
// reader's limits that the writer writes and the reader reads back to the same numbers, or
// refused with obscal::io::InputError; any other exception, a crash or a sanitizer finding is a bug.
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "fuzz_input_file.h"
#include "obscal/io/input_error.h"
#include "obscal/io/kalibr_target_config.h"

namespace {

bool sameTarget(const obscal::CalibrationTarget& a, const obscal::CalibrationTarget& b) {
  return a.kind() == b.kind() && a.corners() == b.corners() && a.gridRows() == b.gridRows() && a.gridCols() == b.gridCols();
}

bool withinLimits(const obscal::CalibrationTarget& t) {
  using namespace obscal::io;
  if (t.kind() == obscal::TargetKind::kAprilGrid) {
    const obscal::AprilGridParameters& p = t.aprilGridParameters();
    return p.tag_cols >= 1 && p.tag_rows >= 1 && p.tag_cols * p.tag_rows <= kMaxAprilGridTags && p.tag_size_m > 0.0;
  }
  const obscal::CheckerboardParameters& p = t.checkerboardParameters();
  return p.corner_cols >= 2 && p.corner_rows >= 2 && p.corner_cols <= kMaxCheckerboardCorners &&
         p.corner_rows <= kMaxCheckerboardCorners && p.row_spacing_m > 0.0 && p.col_spacing_m > 0.0;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace obscal::io;
  const std::string path = obscal::fuzz::writeInputFile(data, size, ".yaml");
  try {
    const obscal::CalibrationTarget target = readKalibrTargetConfig(path);
    if (!withinLimits(target)) std::abort();
    if (!sameTarget(parseKalibrTargetConfig(kalibrTargetConfigText(target), "written"), target)) std::abort();
  } catch (const InputError&) {
    // refused with a message naming the file: the expected outcome for bad input
  }
  return 0;
}
