// What users read about an analytic null direction (calib/observability/null_directions.h): its
// physical meaning and the motion that removes it, made from its kind and the axes it carries. The
// degeneracy checker prints them per cause; verdict_text.h joins them into a parameter's reason and
// advice.
//
// Contract
//   nullDirectionMeaning(d) and nullDirectionAdvice(d) are non-empty for every NullDirectionKind.
//   Vectors print as "(x, y, z)" with 3 decimals, components that round to zero as 0.000 (never
//   -0.000); the IMU-camera kinds that name a body or world axis, and the IMU kinds of a unit body
//   axis (kAttitudeAgainstExtrinsicRotation, kLeverArmAtConstantRate), print its index 0, 1 or 2.
//   Only d.kind, d.axis and d.other are read.
#pragma once

#include <string>

#include "obscal/observability/null_directions.h"

namespace obscal::output {

std::string nullDirectionMeaning(const NullDirection& direction);
std::string nullDirectionAdvice(const NullDirection& direction);

}  // namespace obscal::output
