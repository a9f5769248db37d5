// Making text from input safe to echo into messages and outputs (YAML, JSON, XML).
//
// Contract
//   printableText(s) returns valid UTF-8 with no control characters: each byte that is not part of
//   a well-formed UTF-8 sequence, each C0/C1 control character and DEL (0x7F) is replaced by the
//   four characters "\xNN" (its hex value); tabs and newlines too. Everything else is kept, so
//   printableText(s) == s for ordinary printable UTF-8.
//   quotedField(s) is printableText(s) in single quotes, cut to at most max_chars characters of s
//   (then "...' (N bytes)"), for error messages that echo an input field.
//   utf8SequenceLength(s, i, c) is the length (1-4) of the well-formed UTF-8 sequence starting at
//   s[i] (no overlong form, no surrogate, at most U+10FFFF), with its code point in c; 0 if there is
//   none. Other escapers (HTML) share it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace obscal::io {

std::size_t utf8SequenceLength(std::string_view text, std::size_t i, std::uint32_t& code_point);
std::string printableText(const std::string& text);
std::string quotedField(const std::string& text, std::size_t max_chars = 48);

}  // namespace obscal::io
