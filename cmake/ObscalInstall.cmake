# Installs the engine libraries with an exported CMake package, so that another project can do
#   find_package(obscal REQUIRED)  and link  obscal::core  (and the other obscal:: targets);
# and the five tools with the libraries they load, the launch files, the LCM types and the docs:
#   bin/obscal_{calibrate,degeneracy,simulate,lcm_live,ros_node}
#   lib/obscal/obscal_ros_node               (catkin layout, for roslaunch; share/obscal/package.xml)
#   lib/libobscal_*.so                        (RUNPATH $ORIGIN; tools: $ORIGIN/../lib)
#   share/obscal/launch, share/obscal/lcm/*.lcm, include/obscal_lcm/*.hpp, share/doc/obscal/
# Every RUNPATH is relative to the install layout, so the prefix can be moved or unpacked anywhere.
include(CMakePackageConfigHelpers)

get_property(OBSCAL_EXPORTED_TARGETS GLOBAL PROPERTY OBSCAL_EXPORTED_TARGETS)

get_property(OBSCAL_EXPORTED_INCLUDE_DIRS GLOBAL PROPERTY OBSCAL_EXPORTED_INCLUDE_DIRS)
foreach(dir ${OBSCAL_EXPORTED_INCLUDE_DIRS})
  install(DIRECTORY ${dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endforeach()
install(TARGETS ${OBSCAL_EXPORTED_TARGETS} EXPORT obscalTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT obscalTargets NAMESPACE obscal:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/obscal)

configure_package_config_file(${CMAKE_CURRENT_SOURCE_DIR}/cmake/obscalConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/obscalConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/obscal)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/obscalConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/obscalConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/obscalConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/obscal)

# The tools and the libraries they load, which are not part of the exported engine package.
file(RELATIVE_PATH OBSCAL_BIN_TO_LIB /${CMAKE_INSTALL_BINDIR} /${CMAKE_INSTALL_LIBDIR})
foreach(library obscal_io obscal_io_ros obscal_io_streams obscal_output obscal_cli obscal_calibrate_config obscal_lcm obscal_report
                obscal_report_estimate obscal_report_live obscal_simulation obscal_vision
                obscal_simulation_ros)
  if(TARGET ${library})
    install(TARGETS ${library} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  endif()
endforeach()
foreach(tool obscal_calibrate obscal_degeneracy obscal_simulate obscal_lcm_live obscal_ros_node)
  if(TARGET ${tool})
    # bin/ -> lib/; lib/obscal/ (the ROS node's catkin location) -> lib/.
    set_target_properties(${tool} PROPERTIES INSTALL_RPATH "$ORIGIN/${OBSCAL_BIN_TO_LIB};$ORIGIN/..")
    install(TARGETS ${tool} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  endif()
endforeach()
if(TARGET obscal_lcm_types)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/tools/lcm/types/ DESTINATION ${CMAKE_INSTALL_DATADIR}/obscal/lcm
          FILES_MATCHING PATTERN "*.lcm")
  install(DIRECTORY ${CMAKE_BINARY_DIR}/tools/lcm/generated/obscal_lcm DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endif()
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
