// Number formatting shared by the report's sources (obscal::report::detail).
#pragma once

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace obscal::report::detail {

// %.*g with `digits` significant digits ("0" for both zeros); "inf" / "-inf" / "nan" for non-finite values.
inline std::string number(double v, int digits = 4) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  if (v == 0.0) return "0";  // also -0
  char buffer[40];
  std::snprintf(buffer, sizeof(buffer), "%.*g", digits, v);
  return buffer;
}

// "(a, b, c)" of number().
inline std::string vector(const std::vector<double>& v, int digits = 4) {
  std::string out = "(";
  for (std::size_t k = 0; k < v.size(); ++k) out += (k ? ", " : "") + number(v[k], digits);
  return out + ")";
}

}  // namespace obscal::report::detail
