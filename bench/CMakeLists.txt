find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(blunt_bench ${bench_sources})
target_link_libraries(blunt_bench PRIVATE blunt_model blunt_app benchmark::benchmark)
target_compile_definitions(blunt_bench PRIVATE BLUNT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# Not a Google Benchmark: paints and meshes the torso once per call and prints what it took.
add_executable(blunt_torso_mesh_timing ${CMAKE_CURRENT_SOURCE_DIR}/torso/torso_mesh_timing.cpp)
target_link_libraries(blunt_torso_mesh_timing PRIVATE blunt_anatomy)

# Not a Google Benchmark: a run's frames written by the compressed and the earlier writer.
add_executable(blunt_frame_sizes ${CMAKE_CURRENT_SOURCE_DIR}/torso/frame_sizes.cpp)
target_link_libraries(blunt_frame_sizes PRIVATE blunt_io)

# Not a Google Benchmark: the injury criteria again on a saved run's frames, other averagings.
add_executable(blunt_reassess_injury ${CMAKE_CURRENT_SOURCE_DIR}/torso/reassess_injury.cpp)
target_link_libraries(blunt_reassess_injury PRIVATE blunt_app)
