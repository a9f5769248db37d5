add_subdirectory(io)          # obscal::io (file readers) and obscal::io_ros (bag reader)
add_subdirectory(vision)      # obscal::vision (calibration target detection)
add_subdirectory(cli)         # obscal::cli (the shared command-line options, docs/naming.md)
add_subdirectory(simulation)  # obscal::simulation and obscal_simulate
add_subdirectory(degeneracy)  # obscal_degeneracy
add_subdirectory(output)      # obscal::output (result document shared by the tools)
add_subdirectory(report)      # obscal::report (the HTML calibration report, docs/report.md)
add_subdirectory(calibrate)   # obscal_calibrate
if(OBSCAL_WITH_ROS)
  add_subdirectory(samples)   # the bundled sample bag, simulated at build time
  add_subdirectory(ros)       # obscal_ros_node (docs/ros.md)
endif()
if(OBSCAL_WITH_LCM)
  add_subdirectory(lcm)       # obscal::lcm (LCM types and live node) and obscal_lcm_live
endif()
