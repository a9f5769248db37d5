include(GoogleTest)
set(OBSCAL_TEST_SUPPORT_DIR ${CMAKE_CURRENT_SOURCE_DIR}/support)
# Real recorded data shipped beside the project (never copied into it): ../shared/data. Tests that
# need it skip when it is missing (fail with CI=true); the environment variable of the same name
# overrides this path at run time (test/support/shared_data.h).
get_filename_component(OBSCAL_SHARED_DATA_DIR_DEFAULT ${PROJECT_SOURCE_DIR}/../shared/data ABSOLUTE)
set(OBSCAL_SHARED_DATA_DIR ${OBSCAL_SHARED_DATA_DIR_DEFAULT} CACHE PATH "Directory of the real recorded test data")

# obscal_add_test(name SOURCES... LIBS...): one GoogleTest executable, registered with ctest.
function(obscal_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${OBSCAL_TEST_SUPPORT_DIR})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gmock GTest::gtest_main)
  obscal_set_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

obscal_add_test(core_test
  SOURCES core/lie_group_properties_test.cpp core/group_construction_test.cpp core/ceres_manifolds_test.cpp
          core/trajectory_test.cpp core/schur_complement_test.cpp
  LIBS obscal::core)

add_subdirectory(docs)
add_subdirectory(io)
add_subdirectory(stm)
add_subdirectory(models)
add_subdirectory(observability)
add_subdirectory(initialization)
add_subdirectory(simulation)
add_subdirectory(vision)
add_subdirectory(calib)
add_subdirectory(package)
if(OBSCAL_WITH_LCM)
  add_subdirectory(lcm)
endif()
# The output layer: the verdict texts (reason and advice from the structured causes) and the result
# document.
obscal_add_test(output_test SOURCES output/verdict_text_test.cpp output/null_direction_text_test.cpp
                output/result_document_test.cpp LIBS obscal::output)

add_subdirectory(calibrate)
add_subdirectory(cli)
add_subdirectory(report)
if(OBSCAL_WITH_ROS)
  add_subdirectory(ros)
endif()
