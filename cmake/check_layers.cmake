# Fails when a source file includes a header from a layer above its own. Run on every build (the
# blunt_layers target) and by the layering test. Usage:
#   cmake -DROOT=<source dir> -P cmake/check_layers.cmake
#
# The layers, lowest first. A folder may include its own headers and those of the folders listed
# for it; nothing else of the project. tests/ and bench/ may include anything.
cmake_minimum_required(VERSION 3.25)

set(allowed_core      core)
set(allowed_materials core materials)
set(allowed_elements  core elements)
set(allowed_data      core materials elements data)
set(allowed_io        core materials elements data io)
set(allowed_mesh      core materials elements data io mesh)
set(allowed_anatomy  core materials elements data io mesh anatomy)
set(allowed_contact   core materials elements data contact)
set(allowed_solver    core materials elements data contact solver)
set(allowed_build     core materials elements data io mesh anatomy contact solver build)
# Outside model/: injury and render see the data model (frames, the injury case) and core only,
# as they link it (injury/CMakeLists.txt, render/CMakeLists.txt).
set(model_below_build model/core model/materials model/elements model/data model/io model/mesh
    model/contact model/solver)
set(model_data model/core model/materials model/elements model/data)
set(allowed_injury ${model_data} injury)
set(allowed_render ${model_data} injury render)
# calibrate: the calibration loop's mathematics, unit-tested without the solver.
set(allowed_calibrate model/core calibrate)
# app/, in rooms (app/CMakeLists.txt): case -> output -> figures -> studies -> commands.
set(model_all ${model_below_build} model/anatomy model/build)
set(allowed_app_case     ${model_all} calibrate app/case)
set(allowed_app_output   ${model_all} calibrate injury app/case app/output)
set(allowed_app_figures  ${model_all} calibrate injury render app/case app/output app/figures)
set(allowed_app_studies  ${allowed_app_figures} app/studies)
set(allowed_app_commands ${allowed_app_studies} app/commands)


if(NOT ROOT)
  message(FATAL_ERROR "check_layers: pass -DROOT=<source dir>")
endif()
get_filename_component(ROOT "${ROOT}" ABSOLUTE)

set(violations "")
function(check_folder folder key)  # folder: path under ROOT; key: the allowed_<key> list
  file(GLOB_RECURSE sources "${ROOT}/${folder}/*.cpp" "${ROOT}/${folder}/*.hpp")
  foreach(source IN LISTS sources)
    file(STRINGS "${source}" includes REGEX "^[ \t]*#[ \t]*include[ \t]*\"")
    foreach(line IN LISTS includes)
      string(REGEX REPLACE "^[^\"]*\"([^\"]*)\".*$" "\\1" header "${line}")
      if(header MATCHES "^model/([a-z_]+)/")
        set(target_layer "${CMAKE_MATCH_1}")
        if(folder MATCHES "^model/")
          set(layer_name "${target_layer}")
        else()
          set(layer_name "model/${target_layer}")
        endif()
      elseif(header MATCHES "^(app/[a-z_]+)/")
        set(layer_name "${CMAKE_MATCH_1}")
      elseif(header MATCHES "^(app|injury|render|calibrate)/")
        set(layer_name "${CMAKE_MATCH_1}")
      else()
        continue() # generated headers (blunt_version.hpp) and the like
      endif()
      if(NOT layer_name IN_LIST allowed_${key})
        file(RELATIVE_PATH rel "${ROOT}" "${source}")
        list(APPEND violations "${rel} includes ${header} (a layer above ${folder})")
      endif()
    endforeach()
  endforeach()
  set(violations "${violations}" PARENT_SCOPE)
endfunction()

foreach(layer core materials elements data io mesh anatomy contact solver build)
  check_folder(model/${layer} ${layer})
endforeach()
check_folder(injury injury)
check_folder(render render)
check_folder(calibrate calibrate)
foreach(room case output figures studies commands)
  check_folder(app/${room} app_${room})
endforeach()

if(violations)
  list(JOIN violations "\n  " text)
  message(FATAL_ERROR "Upward includes (layers: core -> materials, elements -> data -> io -> "
                      "mesh -> anatomy -> contact -> solver -> build -> injury -> render -> app: case -> output -> "
                      "figures -> studies -> commands):\n  ${text}\n"
                      "Move the shared type down (model/data holds the data model) or the code up.")
endif()
