#include "obscal/output/verdict_text.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "obscal/output/null_direction_text.h"

namespace obscal::output {
namespace {

std::string joinUnique(const std::vector<std::string>& items) {
  std::vector<std::string> seen;
  std::string out;
  for (const std::string& item : items) {
    if (std::find(seen.begin(), seen.end(), item) != seen.end()) continue;
    seen.push_back(item);
    out += (out.empty() ? "" : "; ") + item;
  }
  return out;
}

// The unit of the weak-axis message, and the factor from the block's SI unit to it.
std::pair<const char*, double> messageUnit(CalibrationBlock block) {
  switch (block) {
    case CalibrationBlock::kExtrinsicRotation:
      return {"deg", 180.0 / M_PI};
    case CalibrationBlock::kExtrinsicTranslation:
      return {"m", 1.0};
    case CalibrationBlock::kTimeOffset:
      break;
  }
  return {"s", 1.0};
}

std::string verdictReason(const ParameterReport& p) {
  switch (p.verdict) {
    case Verdict::kUnobservable: {
      std::vector<std::string> meanings;
      for (const NullDirection& d : p.unobservable_causes) meanings.push_back(nullDirectionMeaning(d));
      return meanings.empty() ? "the data carry no information along this direction" : joinUnique(meanings);
    }
    case Verdict::kWeaklyObservable: {
      const auto [unit, factor] = messageUnit(p.block);
      std::ostringstream msg;
      if (p.weak_axes.empty()) {
        msg << "a posterior standard deviation exceeds the tolerance " << p.tolerance * factor << " " << unit;
        return msg.str();
      }
      const WeakDirection& worst = p.weak_axes.front();
      Eigen::Index axis = 0;
      worst.direction.cwiseAbs().maxCoeff(&axis);
      msg << "posterior standard deviation " << worst.standard_deviation * factor << " " << unit
          << " exceeds the tolerance " << p.tolerance * factor << " " << unit
          << (p.stddev.size() > 1 ? " along axis " + std::string(1, "xyz"[axis]) : std::string());
      return msg.str();
    }
    case Verdict::kObservable:
      break;
  }
  return "determined by the motion to within tolerance";
}

}  // namespace

std::string parameterReason(const ParameterReport& p) {
  if (p.halves_disagreement) {
    std::ostringstream reason;
    reason << "the two halves of the recording disagree by " << p.halves_disagreement->distance_sigma
           << " standard deviations (difference " << p.halves_disagreement->difference.transpose()
           << "), far beyond their reported uncertainty: the noise model does not describe the data";
    return reason.str();
  }
  const std::string reason = verdictReason(p);
  if (p.solver_issue.empty()) return reason;
  return p.solver_issue + (reason.empty() ? "" : "; " + reason);
}

std::string parameterAdvice(const ParameterReport& p) {
  if (p.halves_disagreement) {
    return "check the data for drift, jumps or a changing time offset; record longer or repeat the recording";
  }
  switch (p.verdict) {
    case Verdict::kUnobservable: {
      std::vector<std::string> advice;
      for (const NullDirection& d : p.unobservable_causes) advice.push_back(nullDirectionAdvice(d));
      return advice.empty() ? "move the body with rotation about several axes and varying speed" : joinUnique(advice);
    }
    case Verdict::kWeaklyObservable:
      return "record longer, or with more varied motion (faster turns about several axes, speed changes)";
    case Verdict::kObservable:
      break;
  }
  // The motion determines the block, the solve did not finish: more iterations may, unless the data
  // keep it from converging.
  if (!p.solver_issue.empty()) {
    return "allow the solver more iterations (--max-iterations), or check the data for jumps and gross outliers";
  }
  return "";
}

}  // namespace obscal::output
