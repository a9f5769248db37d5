#include "obscal/io/decimal.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <string>

#include "obscal/core/errors.h"

namespace obscal::io {

std::optional<std::int64_t> parseScaledDecimal(std::string_view text, int scale_exponent) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front()))) text.remove_prefix(1);
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.remove_suffix(1);
  std::size_t i = 0;
  bool negative = false;
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) negative = text[i++] == '-';
  std::string digits;
  int exponent = scale_exponent;  // value = digits * 10^exponent
  bool any_digit = false;
  for (; i < text.size() && std::isdigit(static_cast<unsigned char>(text[i])); ++i, any_digit = true) digits += text[i];
  if (i < text.size() && text[i] == '.') {
    for (++i; i < text.size() && std::isdigit(static_cast<unsigned char>(text[i])); ++i, any_digit = true) {
      digits += text[i];
      --exponent;
    }
  }
  if (!any_digit) return std::nullopt;
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    std::size_t e_start = i + 1;
    if (e_start < text.size() && text[e_start] == '+') ++e_start;
    int e = 0;
    const auto [end, ec] = std::from_chars(text.data() + e_start, text.data() + text.size(), e);
    if (e_start == text.size() || e > 400 || e < -400) return std::nullopt;
    if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
    exponent += e;
    i = text.size();
  }
  if (i != text.size()) return std::nullopt;

  // Drop the digits below the unit, rounding half away from zero.
  bool round_up = false;
  if (exponent < 0) {
    const std::size_t drop = static_cast<std::size_t>(-exponent);
    if (drop > digits.size()) {
      digits.clear();  // every digit is below a tenth of the unit: rounds to zero
    } else {
      round_up = digits[digits.size() - drop] >= '5';
      digits.resize(digits.size() - drop);
    }
    exponent = 0;
  }
  constexpr std::int64_t kMax = std::numeric_limits<std::int64_t>::max();
  std::int64_t value = 0;
  for (const char c : digits) {
    if (value > (kMax - (c - '0')) / 10) return std::nullopt;
    value = value * 10 + (c - '0');
  }
  for (int k = 0; k < exponent; ++k) {
    if (value > kMax / 10) return std::nullopt;
    value *= 10;
  }
  if (round_up) {
    if (value == kMax) return std::nullopt;
    ++value;
  }
  return negative ? -value : value;
}

std::optional<double> parseFiniteDouble(std::string_view text) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front()))) text.remove_prefix(1);
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.remove_suffix(1);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  double value = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::optional<int> parseInteger(std::string_view text) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front()))) text.remove_prefix(1);
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.remove_suffix(1);
  if (text.size() > 1 && text.front() == '+' && text[1] != '-') text.remove_prefix(1);
  int value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || text.empty()) return std::nullopt;
  return value;
}

std::string formatRoundTripDouble(double value) {
  if (!std::isfinite(value)) throw InvalidArgument("formatRoundTripDouble: value is not finite");
  // Python's repr (and so PyYAML, which writes Kalibr's files): the shortest digits, in fixed
  // notation for decimal exponents in [-4, 16), in scientific otherwise.
  char buffer[400];
  std::to_chars_result result = std::to_chars(buffer, buffer + sizeof(buffer), value, std::chars_format::scientific);
  const std::string scientific(buffer, result.ptr);
  const int exponent = std::stoi(scientific.substr(scientific.find('e') + 1));
  if (exponent < -4 || exponent >= 16) {
    const std::size_t e = scientific.find('e');
    return scientific.find('.') < e ? scientific : scientific.substr(0, e) + ".0" + scientific.substr(e);
  }
  result = std::to_chars(buffer, buffer + sizeof(buffer), value, std::chars_format::fixed);
  const std::string fixed(buffer, result.ptr);
  return fixed.find('.') == std::string::npos ? fixed + ".0" : fixed;
}

}  // namespace obscal::io
