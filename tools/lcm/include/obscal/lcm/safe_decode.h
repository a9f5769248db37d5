// Decoding an LCM datagram that may be anything (another publisher's, or damaged).
//
// lcm-gen's decoders check lengths against the buffer, but not a string length of zero or below:
// std::string::assign(p, len - 1) then throws std::length_error (found by test/fuzz's
// fuzz_lcm_decode; a parameter_status_t or calibration_status_t with a zero string length).
//
// Contract: safeDecode(message, data, size) returns true and fills message when the bytes decode;
// otherwise it returns false (decode failed, or the generated code threw), never throws.
#pragma once

#include <exception>

namespace obscal::lcm_bridge {

template <typename Message>
bool safeDecode(Message& message, const void* data, int size) noexcept {
  try {
    return message.decode(data, 0, size) >= 0;
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace obscal::lcm_bridge
