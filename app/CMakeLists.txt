# blunt's application, in rooms, each its own library in the layer order (cmake/check_layers.cmake
# keeps the includes to it):
#   case      reading a case file and its tables: keys, sections, overrides, units
#   output    what a run writes: the output folder, frames, histories, report.json, exit codes
#   figures   the strain maps, plots and the HTML report of a result folder (blunt render)
#   studies   many runs and their measurements: blunt validate, sweep and calibrate
#   commands  the command line: blunt run and check, help, and the dispatch to every command
function(blunt_app_room room)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${room}/*.cpp)
  list(FILTER sources EXCLUDE REGEX ".*/main\\.cpp$")
  add_library(blunt_app_${room} STATIC ${sources})
  target_link_libraries(blunt_app_${room} PUBLIC ${ARGN})
endfunction()

blunt_app_room(case blunt_build blunt_calibrate tomlplusplus::tomlplusplus)
blunt_app_room(output blunt_app_case blunt_injury nlohmann_json::nlohmann_json)
blunt_app_room(figures blunt_app_output blunt_render CLI11::CLI11)
blunt_app_room(studies blunt_app_figures blunt_calibrate)
blunt_app_room(commands blunt_app_studies blunt_model)

# Everything of the application, for the tests and benchmarks.
add_library(blunt_app INTERFACE)
target_link_libraries(blunt_app INTERFACE blunt_app_commands)

add_executable(blunt commands/main.cpp)
target_link_libraries(blunt PRIVATE blunt_app)
