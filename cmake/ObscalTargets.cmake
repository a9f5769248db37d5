# obscal_set_warnings and obscal_engine_library: the settings every obscal target shares.
# obscal_set_warnings(target): the warning set every obscal target compiles with, clean by policy.
function(obscal_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                           -Wold-style-cast -Woverloaded-virtual)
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
