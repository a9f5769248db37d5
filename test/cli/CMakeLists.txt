# The shared command-line options (tools/cli) in process, and every tool's --help against the
# engine's option structs.
obscal_add_test(cli_test
  SOURCES shared_options_test.cpp
  LIBS obscal::cli)

obscal_add_test(cli_vocabulary_test
  SOURCES cli_vocabulary_test.cpp
  LIBS obscal::calib)
add_dependencies(cli_vocabulary_test obscal_calibrate obscal_degeneracy obscal_simulate)
target_compile_definitions(cli_vocabulary_test PRIVATE
  OBSCAL_CALIBRATE_EXE="$<TARGET_FILE:obscal_calibrate>"
  OBSCAL_DEGENERACY_EXE="$<TARGET_FILE:obscal_degeneracy>"
  OBSCAL_SIMULATE_EXE="$<TARGET_FILE:obscal_simulate>")
if(OBSCAL_WITH_LCM)
  add_dependencies(cli_vocabulary_test obscal_lcm_live)
  target_compile_definitions(cli_vocabulary_test PRIVATE OBSCAL_LCM_LIVE_EXE="$<TARGET_FILE:obscal_lcm_live>")
endif()
if(OBSCAL_WITH_ROS)
  add_dependencies(cli_vocabulary_test obscal_ros_node)
  target_compile_definitions(cli_vocabulary_test PRIVATE OBSCAL_ROS_NODE_EXE="$<TARGET_FILE:obscal_ros_node>")
endif()
