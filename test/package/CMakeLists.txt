# find_package(obscal) from another project, against an installed copy of this build.
add_test(NAME CMakePackageTest.ConsumerFindsAndLinksTheEngine
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package_check -P ${CMAKE_CURRENT_SOURCE_DIR}/check_package.cmake)
set_tests_properties(CMakePackageTest.ConsumerFindsAndLinksTheEngine PROPERTIES TIMEOUT 300)
