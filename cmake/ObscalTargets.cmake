# obscal_set_warnings and obscal_export_library: the settings every obscal target shares.
# obscal_set_warnings(target): the warning set every obscal target compiles with, clean by policy.
function(obscal_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                           -Wold-style-cast -Woverloaded-virtual)
endfunction()

# obscal_export_library(target include_dir): installs the library and its headers with the
# exported obscal package (cmake/ObscalInstall.cmake), as obscal::<EXPORT_NAME>.
function(obscal_export_library target include_dir)
  set_property(GLOBAL APPEND PROPERTY OBSCAL_EXPORTED_TARGETS ${target})
  set_property(GLOBAL APPEND PROPERTY OBSCAL_EXPORTED_INCLUDE_DIRS ${include_dir})
endfunction()
