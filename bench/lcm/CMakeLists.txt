# lcm_bench: the input rate obscal_lcm's live node sustains and the latency from a global message
# to the status that includes it. A benchmark, not a test: run the Release build; it prints a table.
# Transport: memq:// (in-process) by default; --udpm runs it over UDP multicast inside a private
# network namespace it creates itself (never the host network).
find_package(CLI11 CONFIG REQUIRED)
# The simulated case as LCM events: obscal_test_support_lcm (test/support), shared with the LCM tests.
add_executable(lcm_bench lcm_bench.cpp)
target_link_libraries(lcm_bench PRIVATE obscal_test_support_lcm CLI11::CLI11)
obscal_set_warnings(lcm_bench)
