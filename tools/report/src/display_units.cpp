#include "obscal/report/display_units.h"

namespace obscal::report {

std::string displayUnit(const std::string& block) {
  if (block == "extrinsic_rotation") return "deg";
  if (block == "extrinsic_translation") return "cm";
  return "ms";
}

double displayScale(const std::string& block) {
  if (block == "extrinsic_rotation") return 180.0 / 3.14159265358979323846;
  if (block == "extrinsic_translation") return 100.0;
  return 1e3;
}

}  // namespace obscal::report
