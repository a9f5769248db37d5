#include "obscal/report/display_units.h"

namespace obscal::report {

std::string displayUnit(CalibrationBlock block) {
  switch (block) {
    case CalibrationBlock::kExtrinsicRotation:
      return "deg";
    case CalibrationBlock::kExtrinsicTranslation:
      return "cm";
    case CalibrationBlock::kTimeOffset:
      break;
  }
  return "ms";
}

double displayScale(CalibrationBlock block) {
  switch (block) {
    case CalibrationBlock::kExtrinsicRotation:
      return 180.0 / 3.14159265358979323846;
    case CalibrationBlock::kExtrinsicTranslation:
      return 100.0;
    case CalibrationBlock::kTimeOffset:
      break;
  }
  return 1e3;
}

}  // namespace obscal::report
