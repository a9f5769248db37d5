// Exact conversion of decimal text to integer nanoseconds.
//
// Stamps in trajectory files are decimal seconds ("1305031098.6659", "1.403715529112143517e+09")
// or integer nanoseconds, sometimes in E-notation ("1.40363657975856E+018"). Parsing them through
// a double would lose up to ~200 ns at today's epochs; these functions work on the digits, so the
// result is the exact decimal value rounded (half away from zero) to the nanosecond.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace obscal::io {

// value * 10^scale_exponent as an integer, from text such as "-12.5e3". nullopt for anything that
// is not a plain finite decimal number or that overflows int64.
std::optional<std::int64_t> parseScaledDecimal(std::string_view text, int scale_exponent);

inline std::optional<std::int64_t> parseSecondsAsNanoseconds(std::string_view text) { return parseScaledDecimal(text, 9); }
inline std::optional<std::int64_t> parseNanoseconds(std::string_view text) { return parseScaledDecimal(text, 0); }

// A finite double, or nullopt (also for "nan", "inf" and trailing garbage).
std::optional<double> parseFiniteDouble(std::string_view text);

// A plain decimal integer ("6", "+6", "-3"; surrounding blanks allowed), or nullopt for anything
// else: "6.0", "6e0", "0x6", trailing garbage, or a value outside the int range.
std::optional<int> parseInteger(std::string_view text);

// The shortest decimal text that parses back to exactly `value` (std::to_chars), as Python's repr
// writes it (fixed notation for decimal exponents in [-4, 16), else scientific) and always with a
// '.' in the mantissa ("1.0", "0.0002", "1.0e-05"), as PyYAML (which writes and reads Kalibr's
// files) does: a YAML 1.1 reader takes it for a float, not an integer or a string. Throws
// InvalidArgument for a non-finite value.
std::string formatRoundTripDouble(double value);

}  // namespace obscal::io
