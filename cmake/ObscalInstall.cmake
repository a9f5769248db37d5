# Installs the engine libraries with an exported CMake package, so that another project can do
#   find_package(obscal REQUIRED)  and link  obscal::core  (and the other obscal:: targets).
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
