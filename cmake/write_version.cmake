# Writes blunt_version.hpp with the commit the sources are at, at every build (configure_file
# rewrites it only when it changes, so an unchanged commit rebuilds nothing). A tree with
# uncommitted changes to tracked files says so ("-dirty"): report.json's provenance and the
# content keys of sweeps and calibrations then never pass a modified build off as the commit.
# Usage: cmake -DSRC=<source dir> -DOUT=<header> -DPROJECT_VERSION=<version> -P write_version.cmake
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${SRC}
  OUTPUT_VARIABLE BLUNT_GIT_HASH OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET
  RESULT_VARIABLE status)
if(NOT status EQUAL 0 OR NOT BLUNT_GIT_HASH)
  set(BLUNT_GIT_HASH "unknown")
else()
  execute_process(COMMAND git status --porcelain --untracked-files=no WORKING_DIRECTORY ${SRC}
    OUTPUT_VARIABLE changes OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(changes)
    string(APPEND BLUNT_GIT_HASH "-dirty")
  endif()
endif()
configure_file(${SRC}/cmake/version.hpp.in ${OUT} @ONLY)
