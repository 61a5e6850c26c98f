cmake_minimum_required(VERSION 3.25)
project(blunt VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BLUNT_WERROR "Treat warnings as errors (CI builds)" ON)
option(BLUNT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(BLUNT_BUILD_BENCH "Build the Google Benchmark programs" ON)
# Target instruction set, e.g. x86-64-v3 (AVX2, FMA) or native: faster element loops on the machine
# it names, but the binary runs only there, and fused multiply-adds change the last bits of results
# (a run stays bitwise identical for any thread count within one build). Empty: baseline x86-64.
set(BLUNT_ARCH "" CACHE STRING "-march= value for blunt's own code (empty: the compiler default)")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(assimp REQUIRED)
find_package(ZLIB REQUIRED) # the compressed frames (model/io/vtu_writer.cpp)
find_package(CGAL 5.5 REQUIRED) # header-only; alpha wrapping and Mesh_3 for the torso (model/anatomy)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_path(GMSH_INCLUDE_DIR gmsh.h REQUIRED)
find_library(GMSH_LIBRARY gmsh REQUIRED)
add_library(gmsh::gmsh UNKNOWN IMPORTED)
set_target_properties(gmsh::gmsh PROPERTIES IMPORTED_LOCATION "${GMSH_LIBRARY}"
  INTERFACE_INCLUDE_DIRECTORIES "${GMSH_INCLUDE_DIR}")

# Version and git hash for the provenance block of report.json and the content keys: written at
# configure time and again at every build (a build after a commit must not name the commit it
# was configured at).
set(BLUNT_VERSION_HEADER ${CMAKE_BINARY_DIR}/generated/blunt_version.hpp)
set(write_version ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${BLUNT_VERSION_HEADER}
  -DPROJECT_VERSION=${PROJECT_VERSION} -P ${CMAKE_SOURCE_DIR}/cmake/write_version.cmake)
execute_process(COMMAND ${write_version})
add_custom_target(blunt_version ALL COMMAND ${write_version} BYPRODUCTS ${BLUNT_VERSION_HEADER}
  COMMENT "Writing the commit into blunt_version.hpp")

add_library(blunt_options INTERFACE)
add_dependencies(blunt_options blunt_version) # every target that compiles against it waits
target_include_directories(blunt_options INTERFACE ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
target_compile_options(blunt_options INTERFACE -Wall -Wextra $<$<BOOL:${BLUNT_WERROR}>:-Werror>)
# sqrt and friends need not set errno (nothing reads it): lets the compiler use the sqrt
# instruction without a library fallback. Results are unchanged.
target_compile_options(blunt_options INTERFACE -fno-math-errno)
if(BLUNT_ARCH)
  target_compile_options(blunt_options INTERFACE -march=${BLUNT_ARCH})
endif()
# g++ 12 at -O3 reports a false -Wrestrict inside std::string concatenation (GCC bug 105651).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(blunt_options INTERFACE -Wno-restrict)
endif()
target_link_libraries(blunt_options INTERFACE Eigen3::Eigen OpenMP::OpenMP_CXX)

add_subdirectory(model)
add_subdirectory(injury)
add_subdirectory(render)
add_subdirectory(calibrate)
add_subdirectory(app)

if(BLUNT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(BLUNT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
