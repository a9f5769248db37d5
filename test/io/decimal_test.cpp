#include "obscal/io/decimal.h"

#include <gtest/gtest.h>

namespace obscal::io {
namespace {

TEST(DecimalTest, ConvertsSecondsToNanosecondsExactly) {
  EXPECT_EQ(parseSecondsAsNanoseconds("1305031098.6659"), 1305031098665900000);
  EXPECT_EQ(parseSecondsAsNanoseconds("1.403715529112143517e+09"), 1403715529112143517);
  EXPECT_EQ(parseSecondsAsNanoseconds("0.000000001"), 1);
  EXPECT_EQ(parseSecondsAsNanoseconds("-2.5"), -2500000000);
  EXPECT_EQ(parseSecondsAsNanoseconds("12"), 12000000000);
  EXPECT_EQ(parseSecondsAsNanoseconds("  7.25  "), 7250000000);
}

TEST(DecimalTest, RoundsBelowANanosecondHalfAwayFromZero) {
  EXPECT_EQ(parseSecondsAsNanoseconds("1.0000000004"), 1000000000);
  EXPECT_EQ(parseSecondsAsNanoseconds("1.0000000005"), 1000000001);
  EXPECT_EQ(parseSecondsAsNanoseconds("-1.0000000005"), -1000000001);
  EXPECT_EQ(parseSecondsAsNanoseconds("0.00000000001"), 0);
}

TEST(DecimalTest, AcceptsENotationNanoseconds) {
  EXPECT_EQ(parseNanoseconds("1.40363657975856E+018"), 1403636579758560000);
  EXPECT_EQ(parseNanoseconds("1403715524907143168"), 1403715524907143168);
  EXPECT_EQ(parseNanoseconds("5e2"), 500);
}

TEST(DecimalTest, RejectsWhatIsNotAFiniteDecimal) {
  for (const char* bad : {"", "abc", "1.2.3", "1e", "nan", "inf", "12x", "Step: 0.005", "1e999", "99999999999999999999"}) {
    EXPECT_FALSE(parseNanoseconds(bad).has_value()) << bad;
  }
  EXPECT_FALSE(parseFiniteDouble("nan").has_value());
  EXPECT_FALSE(parseFiniteDouble("1.5x").has_value());
  EXPECT_EQ(parseFiniteDouble("+2.5e-3"), 2.5e-3);
}

}  // namespace
}  // namespace obscal::io
