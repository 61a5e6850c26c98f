# The layering check must catch an upward include: copies the layered folders into a scratch
# tree, plants one upward include per rule kind (inside model/, and injury/ reaching the
# builders, an app room reaching a room above it), and expects check_layers.cmake to fail naming each planted file.
# Usage: cmake -DROOT=<source dir> -DSCRATCH=<empty dir> -P upward_include_fails.cmake
cmake_minimum_required(VERSION 3.25)

file(REMOVE_RECURSE "${SCRATCH}")
foreach(folder model injury render calibrate app cmake)
  file(COPY "${ROOT}/${folder}" DESTINATION "${SCRATCH}")
endforeach()

# A tree with no planted file passes.
execute_process(COMMAND ${CMAKE_COMMAND} -DROOT=${SCRATCH} -P ${SCRATCH}/cmake/check_layers.cmake
                RESULT_VARIABLE clean_rc OUTPUT_QUIET ERROR_QUIET)
if(NOT clean_rc EQUAL 0)
  message(FATAL_ERROR "the copied tree already fails the layering check")
endif()

file(WRITE "${SCRATCH}/model/data/planted_up.hpp" "#include \"model/solver/run.hpp\"\n")
file(WRITE "${SCRATCH}/model/contact/planted_up.cpp" "#include \"model/build/build_model.hpp\"\n")
file(WRITE "${SCRATCH}/injury/planted_up.cpp" "#include \"model/build/build_model.hpp\"\n")
file(WRITE "${SCRATCH}/calibrate/planted_up.cpp" "#include \"model/solver/run.hpp\"\n")
file(WRITE "${SCRATCH}/app/case/planted_up.cpp" "#include \"app/output/report.hpp\"\n")
file(WRITE "${SCRATCH}/app/studies/planted_up.cpp" "#include \"app/commands/cli.hpp\"\n")
execute_process(COMMAND ${CMAKE_COMMAND} -DROOT=${SCRATCH} -P ${SCRATCH}/cmake/check_layers.cmake
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0)
  message(FATAL_ERROR "check_layers accepted upward includes")
endif()
foreach(planted model/data/planted_up.hpp model/contact/planted_up.cpp injury/planted_up.cpp
                calibrate/planted_up.cpp app/case/planted_up.cpp app/studies/planted_up.cpp)
  string(FIND "${err}" "${planted} includes" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "check_layers did not name ${planted}:\n${err}")
  endif()
endforeach()
file(REMOVE_RECURSE "${SCRATCH}")
