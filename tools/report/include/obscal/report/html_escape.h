// Making text from input safe to put into an HTML document.
//
// Contract
//   escapeHtml(text) returns text that, placed in an element's content or in a double- or
//   single-quoted attribute value, is shown as exactly those characters and can never open or close
//   a tag, an attribute or a character reference:
//     & < > " '            -> &amp; &lt; &gt; &quot; &#39;
//     bytes that are not valid UTF-8 (overlong forms, surrogates, code points above U+10FFFF,
//     truncated sequences), each offending byte -> U+FFFD (the replacement character)
//     C0 controls other than tab, line feed and carriage return, DEL (0x7F) and C1 controls
//     (U+0080..U+009F)     -> U+FFFD
//   The result is therefore always valid UTF-8. Valid UTF-8 text without those characters is
//   returned unchanged.
#pragma once

#include <string>
#include <string_view>

namespace obscal::report {

std::string escapeHtml(std::string_view text);

}  // namespace obscal::report
