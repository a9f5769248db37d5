# obscal_set_warnings, obscal_use_ros and obscal_engine_library: the settings every obscal target shares.
# obscal_set_warnings(target): the warning set every obscal target compiles with, clean by policy.
function(obscal_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                           -Wold-style-cast -Woverloaded-virtual)
endfunction()

# obscal_use_ros(target LIBRARIES...): in a build with OBSCAL_WITH_ROS, links the given ROS adapters
# and defines OBSCAL_WITH_ROS for the target's sources: the switch has one name, in CMake and in C++.
function(obscal_use_ros target)
  if(OBSCAL_WITH_ROS)
    target_link_libraries(${target} PRIVATE ${ARGN})
    target_compile_definitions(${target} PRIVATE OBSCAL_WITH_ROS)
  endif()
endfunction()

# obscal_engine_library(name SOURCES ... [PUBLIC ...] [PRIVATE ...]): the engine library
# obscal_<name>, aliased obscal::<name>, with its headers in ./include, the project's warnings, and
# installed and exported with the obscal package (cmake/ObscalInstall.cmake).
function(obscal_engine_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  set(target obscal_${name})
  add_library(${target} ${ARG_SOURCES})
  add_library(obscal::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name} POSITION_INDEPENDENT_CODE ON)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${target} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE})
  obscal_set_warnings(${target})
  set_property(GLOBAL APPEND PROPERTY OBSCAL_EXPORTED_TARGETS ${target})
  set_property(GLOBAL APPEND PROPERTY OBSCAL_EXPORTED_INCLUDE_DIRS ${CMAKE_CURRENT_SOURCE_DIR}/include)
endfunction()
