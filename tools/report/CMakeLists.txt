# obscal::report -- the self-contained HTML calibration report (docs/report.md). ROS-free and
# LCM-free: the tools fill ReportData, this library renders and writes it. Of the engine it uses
# only the block vocabulary (CalibrationBlock, for the display units).
add_library(obscal_report src/html_escape.cpp src/display_units.cpp src/svg_plot.cpp src/plot_sections.cpp src/html_report.cpp)
add_library(obscal::report ALIAS obscal_report)
target_include_directories(obscal_report PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(obscal_report PUBLIC Eigen3::Eigen obscal::observability PRIVATE obscal::io)
target_compile_definitions(obscal_report PRIVATE OBSCAL_VERSION_STRING="${PROJECT_VERSION}")
obscal_set_warnings(obscal_report)

# The calibrator's result as report data (parameter rows, counts, block covariances): shared by the
# calibration tools, kept apart so that obscal::report itself depends on nothing of the engine.
add_library(obscal_report_estimate src/estimate_report.cpp)
add_library(obscal::report_estimate ALIAS obscal_report_estimate)
target_link_libraries(obscal_report_estimate PUBLIC obscal::report obscal::calib PRIVATE obscal::output)
obscal_set_warnings(obscal_report_estimate)

# The report of the live tools at shutdown (estimate and input document only).
add_library(obscal_report_live src/live_report.cpp)
add_library(obscal::report_live ALIAS obscal_report_live)
target_link_libraries(obscal_report_live PUBLIC obscal::report_estimate obscal::output)
obscal_set_warnings(obscal_report_live)
