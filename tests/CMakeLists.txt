find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB_RECURSE test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(blunt_tests ${test_sources})
target_link_libraries(blunt_tests PRIVATE blunt_app GTest::gtest GTest::gtest_main)
target_compile_definitions(blunt_tests PRIVATE BLUNT_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  BLUNT_EXECUTABLE="$<TARGET_FILE:blunt>")
add_dependencies(blunt_tests blunt)
# Passive waiting: OpenMP threads sleep at barriers instead of spinning, which matters when
# ctest runs several test processes on the same two cores.
gtest_discover_tests(blunt_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE")
