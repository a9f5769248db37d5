#include "obscal/report/html_escape.h"

#include <gtest/gtest.h>

#include "html_checks.h"

namespace obscal::test {
namespace {

using report::escapeHtml;

// A string a hostile or broken input could carry: markup, both quotes, an entity, DEL, C0 and C1
// controls, and invalid UTF-8 (a lone continuation byte, an overlong '/', a truncated sequence, a
// UTF-16 surrogate, a byte that never occurs in UTF-8).
const std::string kHostile = std::string("<script>alert(\"x\")</script>' onload='x' &amp; \x7F \x01 ") +
                             "\xC2\x85 \x80 \xC0\xAF \xE2\x82 \xED\xA0\x80 \xFF end";

TEST(HtmlEscapeTest, HostileStringComesOutInert) {
  const std::string out = escapeHtml(kHostile);
  EXPECT_TRUE(isValidUtf8(out));
  for (char c : {'<', '>', '"', '\'', '\x7F', '\x01'}) EXPECT_EQ(out.find(c), std::string::npos) << int(c);
  EXPECT_NE(out.find("&lt;script&gt;alert(&quot;x&quot;)&lt;/script&gt;&#39; onload=&#39;x&#39; &amp;amp;"),
            std::string::npos) << out;
  // Every ampersand starts one of the five entities the escaper writes.
  for (std::size_t p = out.find('&'); p != std::string::npos; p = out.find('&', p + 1)) {
    const std::string rest = out.substr(p, 6);
    EXPECT_TRUE(rest.rfind("&amp;", 0) == 0 || rest.rfind("&lt;", 0) == 0 || rest.rfind("&gt;", 0) == 0 ||
                rest.rfind("&quot;", 0) == 0 || rest.rfind("&#39;", 0) == 0) << rest;
  }
  EXPECT_NE(out.find(" end"), std::string::npos);
}

TEST(HtmlEscapeTest, EachInvalidByteBecomesOneReplacementCharacter) {
  const std::string replacement = "\xEF\xBF\xBD";
  EXPECT_EQ(escapeHtml("\x7F"), replacement);
  EXPECT_EQ(escapeHtml("\xFF"), replacement);
  EXPECT_EQ(escapeHtml("\xC0\xAF"), replacement + replacement);      // overlong: two invalid bytes
  EXPECT_EQ(escapeHtml("\xED\xA0\x80"), replacement + replacement + replacement);  // surrogate
  EXPECT_EQ(escapeHtml("a\xE2\x82"), "a" + replacement + replacement);  // truncated at the end
  EXPECT_EQ(escapeHtml("\xC2\x85"), replacement);                        // C1 control NEL
}

TEST(HtmlEscapeTest, ValidTextIsUnchanged) {
  const std::string text = "T_body_sensor r_cb_b (0.25, -0.1) \xCE\xB1\xCF\x84 \xE2\x86\x92 \xF0\x9F\x9A\x97\ttab\nline";
  EXPECT_EQ(escapeHtml(text), text);
  EXPECT_EQ(escapeHtml(""), "");
}

}  // namespace
}  // namespace obscal::test
