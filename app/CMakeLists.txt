file(GLOB_RECURSE app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER app_sources EXCLUDE REGEX ".*/main\\.cpp$")
add_library(blunt_app STATIC ${app_sources})
target_link_libraries(blunt_app PUBLIC blunt_model blunt_injury blunt_render blunt_calibrate
  tomlplusplus::tomlplusplus CLI11::CLI11 nlohmann_json::nlohmann_json)
add_executable(blunt main.cpp)
target_link_libraries(blunt PRIVATE blunt_app)
