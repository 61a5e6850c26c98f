find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(blunt_bench ${bench_sources})
target_link_libraries(blunt_bench PRIVATE blunt_model benchmark::benchmark)
