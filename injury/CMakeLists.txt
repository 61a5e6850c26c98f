file(GLOB_RECURSE injury_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(blunt_injury STATIC ${injury_sources})
# The injury criteria read frames and the injury case: the data model and core, nothing else.
target_link_libraries(blunt_injury PUBLIC blunt_data)
