// The report's display units per calibration block name: rotation in deg, translation in cm, time
// offset in ms (SI values are multiplied by displayScale). Unknown names are treated as times.
#pragma once

#include <string>

namespace obscal::report {

std::string displayUnit(const std::string& block);
double displayScale(const std::string& block);

}  // namespace obscal::report
