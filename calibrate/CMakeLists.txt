# The calibration loop's mathematics (statistics, permutation tests, data checks, surrogates,
# bounded optimisation, cross-validation, effect selection): numbers in, numbers out, no solver,
# so that every piece is unit-tested on hand-computable cases. May use model/core and NLopt only
# (cmake/check_layers.cmake).
find_package(NLopt REQUIRED)
file(GLOB calibrate_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(blunt_calibrate STATIC ${calibrate_sources})
target_link_libraries(blunt_calibrate PUBLIC blunt_core NLopt::nlopt)
add_dependencies(blunt_calibrate blunt_layers)
