# Fails when a file in lib/<module>/ includes a header of a module it does not
# link (lib/CMakeLists.txt): the build shares one include root, so only this
# check keeps e.g. lib/domains/ from including "learners/learner.h".
#
#   cmake -DLIB_DIR=<dir> -DLAYERING="core:core|config:config,core|..." -P check_layering.cmake
#
# LAYERING lists, per module, the modules it may include (itself and what it
# links, transitively); the `layering` CTest test passes what lib/CMakeLists.txt
# declares. Both "module/x.h" and <module/x.h> includes are checked; includes
# of anything that is not a module (Eigen/..., system headers) are ignored.
cmake_minimum_required(VERSION 3.22)
if(NOT LIB_DIR OR NOT LAYERING)
  message(FATAL_ERROR "usage: cmake -DLIB_DIR=<dir> -DLAYERING=<module:allowed,...|...> -P check_layering.cmake")
endif()

string(REPLACE "|" ";" entries "${LAYERING}")
set(modules)
foreach(entry IN LISTS entries)
  string(REPLACE ":" ";" parts "${entry}")
  list(GET parts 0 module)
  list(GET parts 1 allowed)
  string(REPLACE "," ";" allowed_${module} "${allowed}")
  list(APPEND modules ${module})
endforeach()

set(violations 0)
set(checked 0)
foreach(module IN LISTS modules)
  file(GLOB_RECURSE files RELATIVE ${LIB_DIR} ${LIB_DIR}/${module}/*)
  foreach(file IN LISTS files)
    math(EXPR checked "${checked} + 1")
    file(STRINGS ${LIB_DIR}/${file} includes REGEX "^[ \t]*#[ \t]*include[ \t]*[\"<][^\">/]+/")
    foreach(line IN LISTS includes)
      string(REGEX MATCH "[\"<]([^\">/]+)/" _ "${line}")
      set(included ${CMAKE_MATCH_1})
      if(included IN_LIST modules AND NOT included IN_LIST allowed_${module})
        string(REPLACE ";" ", " may "${allowed_${module}}")
        string(STRIP "${line}" line)
        message("lib/${file}: ${line}: ${module} may include only ${may}")
        math(EXPR violations "${violations} + 1")
      endif()
    endforeach()
  endforeach()
endforeach()

if(violations GREATER 0)
  message(FATAL_ERROR "${violations} include(s) against the layering of lib/CMakeLists.txt")
endif()
message("layering: ${checked} files of ${LIB_DIR} include only modules below them")
