// The JSON output of obscal_degeneracy (schema: docs/degeneracy.md). Standard deviations are in
// SI units (rad, m, s); an infinite one (an axis along an unobservable direction) is null.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "obscal/observability/degeneracy_check.h"

namespace obscal::degeneracy {

struct RunDescription {
  std::string source;
  std::string format;
  std::size_t poses = 0;
  double window_s = 0.0;
  std::vector<std::string> assumptions;
};

nlohmann::json windowJson(const WindowReport& report, const DegeneracyOptions& options);
nlohmann::json runJson(const RunDescription& run, const DegeneracyOptions& options, const WindowReport& overall,
                       const std::vector<WindowReport>& windows);

}  // namespace obscal::degeneracy
