# obscal_degeneracy -- the command-line degeneracy checker (docs/degeneracy.md).
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
add_executable(obscal_degeneracy
  src/main.cpp
  src/pose_input.cpp
  src/report_json.cpp
  src/report_text.cpp
  src/report_html.cpp)
target_link_libraries(obscal_degeneracy PRIVATE obscal::observability obscal::cli obscal::io_streams obscal::report
                                                obscal::output CLI11::CLI11 nlohmann_json::nlohmann_json)
obscal_set_warnings(obscal_degeneracy)
