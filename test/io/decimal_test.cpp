#include "obscal/io/decimal.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>

#include <gtest/gtest.h>

#include "obscal/core/errors.h"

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

TEST(DecimalTest, ParsesPlainIntegersOnly) {
  EXPECT_EQ(parseInteger("6"), 6);
  EXPECT_EQ(parseInteger(" +6 "), 6);
  EXPECT_EQ(parseInteger("-3"), -3);
  for (const char* text : {"6.0", "6e0", "0x6", "6 tags", "", "+", "+-3", "99999999999"}) {
    EXPECT_FALSE(parseInteger(text).has_value()) << text;
  }
}

TEST(DecimalTest, FormatsDoublesThatReadBackExactlyAsFloats) {
  EXPECT_EQ(formatRoundTripDouble(1.0), "1.0");
  EXPECT_EQ(formatRoundTripDouble(0.0), "0.0");
  EXPECT_EQ(formatRoundTripDouble(-0.0016), "-0.0016");
  EXPECT_EQ(formatRoundTripDouble(1.5e-5), "1.5e-05");
  EXPECT_EQ(formatRoundTripDouble(1e-5), "1.0e-05");  // PyYAML reads "1e-05" as a string
  EXPECT_EQ(formatRoundTripDouble(1e22), "1.0e+22");
  EXPECT_EQ(formatRoundTripDouble(0.0002), "0.0002");
  EXPECT_EQ(formatRoundTripDouble(1234567.0), "1234567.0");
  EXPECT_EQ(formatRoundTripDouble(1e16), "1.0e+16");
  EXPECT_EQ(formatRoundTripDouble(0.1 + 0.2), "0.30000000000000004");
  std::mt19937_64 rng(14);
  std::uniform_int_distribution<std::uint64_t> bits;
  for (int k = 0; k < 2000; ++k) {
    const std::uint64_t b = bits(rng);
    double value = 0.0;
    std::memcpy(&value, &b, sizeof(value));
    if (!std::isfinite(value)) continue;
    const std::string text = formatRoundTripDouble(value);
    EXPECT_EQ(parseFiniteDouble(text), value) << text;
    EXPECT_NE(text.substr(0, text.find('e')).find('.'), std::string::npos) << text;
  }
  EXPECT_THROW(formatRoundTripDouble(std::nan("")), InvalidArgument);
}

}  // namespace
}  // namespace obscal::io
