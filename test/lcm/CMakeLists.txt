# LCM adapter tests: the live tool over real UDP multicast inside a private network namespace, over
# LCM's log-file provider, and under malformed, out-of-order and burst input.
find_package(CLI11 CONFIG REQUIRED)

add_executable(lcm_test_publisher lcm_test_publisher.cpp)
target_link_libraries(lcm_test_publisher PRIVATE obscal_test_support_lcm CLI11::CLI11)
obscal_set_warnings(lcm_test_publisher)

add_executable(lcm_status_probe lcm_status_probe.cpp)
target_link_libraries(lcm_status_probe PRIVATE obscal::lcm_types obscal::output CLI11::CLI11)
obscal_set_warnings(lcm_status_probe)

obscal_add_test(lcm_test
  SOURCES lcm_live_test.cpp
  LIBS obscal_test_support_lcm)
target_compile_definitions(lcm_test PRIVATE
  OBSCAL_LCM_LIVE_EXE="$<TARGET_FILE:obscal_lcm_live>"
  OBSCAL_LCM_PUBLISHER_EXE="$<TARGET_FILE:lcm_test_publisher>"
  OBSCAL_LCM_PROBE_EXE="$<TARGET_FILE:lcm_status_probe>")
add_dependencies(lcm_test obscal_lcm_live lcm_test_publisher lcm_status_probe)

obscal_add_test(lcm_node_test
  SOURCES live_node_test.cpp
  LIBS obscal_test_support_lcm)

obscal_add_test(lcm_decode_test
  SOURCES safe_decode_test.cpp
  LIBS obscal::lcm_types)
target_include_directories(lcm_decode_test PRIVATE ${PROJECT_SOURCE_DIR}/tools/lcm/include)
target_compile_options(lcm_decode_test PRIVATE -Wno-maybe-uninitialized)  # GCC, inside lcm-gen code

obscal_add_test(lcm_conversion_test
  SOURCES message_conversion_test.cpp
  LIBS obscal::lcm)
target_compile_options(lcm_conversion_test PRIVATE -Wno-maybe-uninitialized)  # GCC, inside lcm-gen code
