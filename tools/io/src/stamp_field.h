// The stamp column of the text readers (pose_files.cpp, imu_files.cpp): one parser, so that every
// reader refuses the same stamps (not a number, or outside core/time.h's plausible range, where
// later stamp arithmetic could overflow) with the same words.
#pragma once

#include <optional>
#include <string>

#include "obscal/core/time.h"

namespace obscal::io::detail {

// The stamp in `field`, in seconds (in_ns false) or integer nanoseconds (in_ns true), if it is a
// number within isPlausibleStamp; otherwise nullopt, with the reason in `why`.
std::optional<Timestamp> parseStamp(const std::string& field, bool in_ns, std::string& why);

}  // namespace obscal::io::detail
