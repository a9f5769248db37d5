// What users read about a parameter block: the reason for its verdict and trust, and the advice that
// would lift a limitation, made from the calibrator's structured causes (calib/calibration_result.h).
// Every tool (result file, summary, HTML report, ROS diagnostics, LCM status) shows these texts.
//
// Contract
//   parameterReason(p), in order of precedence:
//     the split-half check rejected the block: "the two halves of the recording disagree by D standard
//       deviations (difference d), far beyond their reported uncertainty: the noise model does not
//       describe the data";
//     otherwise the verdict's reason, prefixed by the solver's note and "; " when the solve stopped at
//     its iteration limit:
//       unobservable: the meanings of the null directions that cause it (null_direction_text.h), each once,
//         joined by "; "
//         ("the data carry no information along this direction" when it is only numerically null);
//       weakly observable: "posterior standard deviation S exceeds the tolerance T along axis a" for
//         the worst axis (rotations in deg, translations in m, the time offset in s);
//       observable: "determined by the motion to within tolerance".
//   parameterAdvice(p): the motion or check that would help; for an observable block whose solve
//     did not converge, more iterations; empty for an observable block that the split-half check did
//     not reject and whose solve converged.
#pragma once

#include <string>

#include "obscal/calib/calibration_result.h"

namespace obscal::output {

std::string parameterReason(const ParameterReport& report);
std::string parameterAdvice(const ParameterReport& report);

}  // namespace obscal::output
