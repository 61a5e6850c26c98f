# The model library, one target per folder, each linking only the layers below it:
#   core -> materials, elements -> data -> io -> mesh -> anatomy -> contact -> solver -> build
# data/ is the data model (Case, Model, SolverState, Frame, summaries): headers only, so injury,
# render and calibration can use it with frames and run_model (solver) and nothing above.
# cmake/check_layers.cmake fails the build when a file includes a header of a higher layer.

# blunt_layer(NAME [PUBLIC deps...] [PRIVATE deps...]): a static library of model/NAME/*.cpp, or
# an interface library when the folder holds headers only.
function(blunt_layer name)
  cmake_parse_arguments(arg "" "" "PUBLIC;PRIVATE" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  if(sources)
    add_library(blunt_${name} STATIC ${sources})
    target_link_libraries(blunt_${name} PUBLIC ${arg_PUBLIC} PRIVATE ${arg_PRIVATE})
    add_dependencies(blunt_${name} blunt_layers)
  else()
    add_library(blunt_${name} INTERFACE)
    target_link_libraries(blunt_${name} INTERFACE ${arg_PUBLIC})
  endif()
endfunction()

add_custom_target(blunt_layers
  COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_SOURCE_DIR} -P ${CMAKE_SOURCE_DIR}/cmake/check_layers.cmake
  COMMENT "Checking that no folder includes a layer above it")

blunt_layer(core PUBLIC blunt_options)
blunt_layer(materials PUBLIC blunt_core)
blunt_layer(elements PUBLIC blunt_core)
blunt_layer(data PUBLIC blunt_materials blunt_elements)
blunt_layer(io PUBLIC blunt_data PRIVATE gmsh::gmsh assimp::assimp ZLIB::ZLIB)
blunt_layer(mesh PUBLIC blunt_io PRIVATE gmsh::gmsh)
# anatomy: the torso from BodyParts3D surfaces (label image, CGAL Mesh_3); CGAL stays private.
blunt_layer(anatomy PUBLIC blunt_mesh PRIVATE CGAL::CGAL)
blunt_layer(contact PUBLIC blunt_data)
blunt_layer(solver PUBLIC blunt_contact)
# The batch element kernel, one translation unit per instruction set, generated from one source
# (solver/element_batch_isa.cpp.in): they differ only in the lane count and the target.
foreach(isa_spec "sse2;2;sse2" "avx2;4;avx2" "avx512;8;avx512f")
  list(GET isa_spec 0 BATCH_ISA)
  list(GET isa_spec 1 BATCH_LANES)
  list(GET isa_spec 2 BATCH_TARGET)
  set(generated ${CMAKE_BINARY_DIR}/generated/model/solver/element_batch_${BATCH_ISA}.cpp)
  configure_file(solver/element_batch_isa.cpp.in ${generated} @ONLY)
  target_sources(blunt_solver PRIVATE ${generated})
  list(APPEND batch_sources ${generated})
endforeach()
# The batch element kernels compute each lane as the scalar kernel computes that element; g++
# contracts a * b + c into a fused multiply-add wherever the target has one (AVX-512F implies
# FMA; so does BLUNT_ARCH=x86-64-v3), which rounds once instead of twice. Kept off in both
# kernels and in the scalar update of plastic_kinematic (its lanes share its code), so that every
# instruction set gives the same bits (tests/verification/test_batch_kernel.cpp).
set_source_files_properties(solver/element_forces.cpp materials/plastic_kinematic.cpp
  ${batch_sources} PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
blunt_layer(build PUBLIC blunt_solver blunt_mesh blunt_anatomy)

# Everything the app needs from the model.
add_library(blunt_model INTERFACE)
target_link_libraries(blunt_model INTERFACE blunt_build)
