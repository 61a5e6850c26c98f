file(GLOB_RECURSE model_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(blunt_model STATIC ${model_sources})
target_link_libraries(blunt_model PUBLIC blunt_options PRIVATE gmsh::gmsh assimp::assimp)
