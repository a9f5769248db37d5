# find_package(obscal) from another project, against an installed copy of this build.
add_test(NAME CMakePackageTest.ConsumerFindsAndLinksTheEngine
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package_check -P ${CMAKE_CURRENT_SOURCE_DIR}/check_package.cmake)
set_tests_properties(CMakePackageTest.ConsumerFindsAndLinksTheEngine PROPERTIES TIMEOUT 300)

# cmake --install into a temporary prefix; every tool runs from there (test/package/install_test.sh).
if(OBSCAL_WITH_ROS AND OBSCAL_WITH_LCM)
  add_test(NAME InstallTest.EveryToolRunsFromATemporaryPrefix
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_BINARY_DIR})
  set_tests_properties(InstallTest.EveryToolRunsFromATemporaryPrefix PROPERTIES TIMEOUT 300)
endif()
