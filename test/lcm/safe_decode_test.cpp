// Decoding damaged datagrams (found by fuzz_lcm_decode): lcm-gen's decoder threw std::length_error
// for a string length of zero and overflowed for INT_MIN; the generated code is patched at build time
// (tools/lcm/patch_generated.cmake) and safeDecode catches whatever remains.
#include "obscal/lcm/safe_decode.h"

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>
#include <obscal_lcm/parameter_status_t.hpp>

namespace obscal::lcm_bridge {
namespace {

std::vector<std::uint8_t> encoded(const obscal_lcm::parameter_status_t& m) {
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(m.getEncodedSize()));
  m.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  return bytes;
}

obscal_lcm::parameter_status_t sample() {
  obscal_lcm::parameter_status_t m{};
  m.name = "extrinsic_rotation";
  m.verdict = "observable";
  m.dimension = 3;
  m.stddev = {0.1, 0.2, 0.3};
  m.reason = "";
  m.advice = "";
  return m;
}

TEST(SafeDecodeTest, ValidDatagramDecodes) {
  const std::vector<std::uint8_t> bytes = encoded(sample());
  obscal_lcm::parameter_status_t out;
  ASSERT_TRUE(safeDecode(out, bytes.data(), static_cast<int>(bytes.size())));
  EXPECT_EQ(out.name, "extrinsic_rotation");
  EXPECT_EQ(out.stddev.size(), 3u);
}

TEST(SafeDecodeTest, ZeroStringLengthIsUndecodableNotAnException) {
  std::vector<std::uint8_t> bytes = encoded(sample());
  // After the 8-byte hash: the name's int32 length (big-endian), set to 0.
  std::memset(bytes.data() + 8, 0, 4);
  obscal_lcm::parameter_status_t raw;
  EXPECT_LT(raw.decode(bytes.data(), 0, static_cast<int>(bytes.size())), 0) << "the generated decoder is not patched";
  obscal_lcm::parameter_status_t out;
  EXPECT_FALSE(safeDecode(out, bytes.data(), static_cast<int>(bytes.size())));
  // INT_MIN: "len - 1" overflowed in the unpatched decoder.
  const std::uint8_t int_min[4] = {0x80, 0, 0, 0};
  std::memcpy(bytes.data() + 8, int_min, 4);
  EXPECT_LT(raw.decode(bytes.data(), 0, static_cast<int>(bytes.size())), 0);
}

TEST(SafeDecodeTest, TruncatedDatagramIsUndecodable) {
  const std::vector<std::uint8_t> bytes = encoded(sample());
  obscal_lcm::parameter_status_t out;
  for (std::size_t size = 0; size < bytes.size(); ++size) {
    EXPECT_FALSE(safeDecode(out, bytes.data(), static_cast<int>(size))) << size;
  }
}

}  // namespace
}  // namespace obscal::lcm_bridge
