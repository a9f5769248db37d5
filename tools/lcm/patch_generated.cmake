# Run after lcm-gen on each generated header (-DHEADER=...): lcm-gen 1.4's decoders check a string's
# length against the buffer but not that it is positive, so a length of 0 throws std::length_error
# and INT_MIN overflows (UBSan), both found by test/fuzz's fuzz_lcm_decode. The check is added here;
# a non-positive length then fails the decode like any other bad length (returns -1).
file(READ ${HEADER} text)
string(REGEX REPLACE "if\\(__([A-Za-z0-9_]+)_len__ > maxlen - pos\\) return -1;"
       "if(__\\1_len__ <= 0 || __\\1_len__ > maxlen - pos) return -1;" patched "${text}")
if(NOT patched STREQUAL text)
  file(WRITE ${HEADER} "${patched}")
endif()
