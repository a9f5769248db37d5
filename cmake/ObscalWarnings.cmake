# obscal_set_warnings(target): the warning set every obscal target compiles with, clean by policy.
function(obscal_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                           -Wold-style-cast -Woverloaded-virtual -Wnull-dereference)
endfunction()
