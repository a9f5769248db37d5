// GoogleTest parameter names for motion types: "one-axis-rotation" -> "OneAxisRotation".
#pragma once

#include <cctype>
#include <string>

#include <gtest/gtest.h>

#include "obscal/simulation/motion_type.h"

inline std::string motionTestName(const testing::TestParamInfo<obscal::simulation::MotionType>& info) {
  std::string name;
  bool upper = true;
  for (const char c : obscal::simulation::motionTypeName(info.param)) {
    if (c == '-') {
      upper = true;
    } else {
      name += upper ? static_cast<char>(std::toupper(static_cast<unsigned char>(c))) : c;
      upper = false;
    }
  }
  return name;
}
