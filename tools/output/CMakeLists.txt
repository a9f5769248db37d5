# obscal::output -- the result document (YAML, JSON), launch snippet, verdict and null-direction texts every
# tool writes.
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
add_library(obscal_output src/result_document.cpp src/verdict_text.cpp src/null_direction_text.cpp)
add_library(obscal::output ALIAS obscal_output)
target_include_directories(obscal_output PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(obscal_output PUBLIC obscal::calib nlohmann_json::nlohmann_json PRIVATE yaml-cpp obscal::io)
obscal_set_warnings(obscal_output)
