# Tests of obscal::report: escaping, the SVG helpers, the rendered page; and (with the ROS build,
# which makes the bundled sample) the demo's report rendered by headless Chromium.
obscal_add_test(report_test
  SOURCES html_escape_test.cpp svg_plot_test.cpp html_report_test.cpp
  LIBS obscal::report obscal::core)
