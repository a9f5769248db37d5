# Tests of obscal::report: escaping, the SVG helpers, the rendered page; and (with the ROS build,
# which makes the bundled sample) the demo's report rendered by headless Chromium.
obscal_add_test(report_test
  SOURCES html_escape_test.cpp svg_plot_test.cpp html_report_test.cpp
  LIBS obscal::report obscal::core)

if(OBSCAL_WITH_ROS)
  find_package(OpenCV 4 REQUIRED COMPONENTS core imgcodecs)
  obscal_add_test(report_browser_test
    SOURCES report_browser_test.cpp
    LIBS obscal::report ${OpenCV_LIBS})
  target_include_directories(report_browser_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
  add_dependencies(report_browser_test obscal_calibrate obscal_degeneracy obscal_sample_data)
  target_compile_definitions(report_browser_test PRIVATE
    OBSCAL_CALIBRATE_EXE="$<TARGET_FILE:obscal_calibrate>"
    OBSCAL_DEGENERACY_EXE="$<TARGET_FILE:obscal_degeneracy>"
    OBSCAL_SAMPLE_DIR="${CMAKE_BINARY_DIR}/samples/planar")

  obscal_add_test(report_cli_test SOURCES report_cli_test.cpp LIBS obscal::core)
  add_dependencies(report_cli_test obscal_calibrate obscal_degeneracy obscal_sample_data)
  target_compile_definitions(report_cli_test PRIVATE
    OBSCAL_CALIBRATE_EXE="$<TARGET_FILE:obscal_calibrate>"
    OBSCAL_DEGENERACY_EXE="$<TARGET_FILE:obscal_degeneracy>"
    OBSCAL_SAMPLE_DIR="${CMAKE_BINARY_DIR}/samples/planar")
endif()
