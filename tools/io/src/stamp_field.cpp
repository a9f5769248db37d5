#include "stamp_field.h"

#include <cmath>

#include "obscal/io/decimal.h"
#include "obscal/io/printable_text.h"

namespace obscal::io::detail {

std::optional<Timestamp> parseStamp(const std::string& field, bool in_ns, std::string& why) {
  const auto t = in_ns ? parseNanoseconds(field) : parseSecondsAsNanoseconds(field);
  if (t && isPlausibleStamp(*t)) return t;
  const auto as_double = parseFiniteDouble(field);
  if (!as_double) {
    why = "timestamp " + quotedField(field) + " is not a number (expected " +
          (in_ns ? "integer nanoseconds" : "seconds, e.g. 1403636579.763555") + ")";
  } else if (!in_ns && std::abs(*as_double) > 1e11) {
    why = "timestamp " + quotedField(field) + " is too large for seconds: this format's stamps are in seconds, " +
          "and this looks like nanoseconds (divide by 1e9, or use the EuRoC CSV format)";
  } else {
    why = "timestamp " + quotedField(field) + " is outside the plausible range of +-4.3e9 s";
  }
  return std::nullopt;
}

}  // namespace obscal::io::detail
