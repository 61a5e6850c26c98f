file(GLOB_RECURSE render_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(blunt_render STATIC ${render_sources})
target_link_libraries(blunt_render PUBLIC blunt_solver PRIVATE PkgConfig::OSMESA)
