# One static library per directory of lib/, each linking PUBLIC only the
# module(s) directly below it, so a module can only use code from below:
#
#   core <- config <- results <- runs            (generic: tables, statistics, run machinery)
#   core <- config <- domains <- {pg, sparse, control} <- learners
#   {learners, runs} <- rl <- families <- apps       (the RL protocol; the problem families)
#   {learners, runs} <- supervised <- families       (regression and classification tasks)
#
# Headers are all included as "<module>/x.h" from this one include root, so
# the compiler alone cannot stop an upward #include; the CTest test `layering`
# (cmake/check_layering.cmake) checks every lib/<module>/ file's includes
# against the modules it links. tadell_lib links them all for apps, tests and
# bench.

# tadell_module(NAME DEPS <modules below> [LIBS <external targets>] [SOURCES <extra>])
# Globs lib/NAME/*.cc (CONFIGURE_DEPENDS: new files are picked up by the next
# build) into the static library tadell_NAME.
set(TADELL_MODULES)
function(tadell_module name)
  cmake_parse_arguments(ARG "" "" "DEPS;LIBS;SOURCES" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cc)
  add_library(tadell_${name} STATIC ${sources} ${ARG_SOURCES})
  target_include_directories(tadell_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  set(deps)
  set(allowed ${name})
  foreach(dep IN LISTS ARG_DEPS)
    list(APPEND deps tadell_${dep})
    get_property(dep_allowed GLOBAL PROPERTY TADELL_MODULE_ALLOWS_${dep})
    list(APPEND allowed ${dep_allowed})
  endforeach()
  list(REMOVE_DUPLICATES allowed)
  target_link_libraries(tadell_${name} PUBLIC ${deps} ${ARG_LIBS} PRIVATE tadell_warnings)
  # The modules NAME may include: itself and everything it links, transitively.
  set_property(GLOBAL PROPERTY TADELL_MODULE_ALLOWS_${name} ${allowed})
  string(REPLACE ";" "," allowed_csv "${allowed}")
  set(TADELL_MODULES ${TADELL_MODULES} ${name} PARENT_SCOPE)
  set_property(GLOBAL APPEND PROPERTY TADELL_LAYERING "${name}:${allowed_csv}")
endfunction()

configure_file(core/version.cc.in ${CMAKE_CURRENT_BINARY_DIR}/version.cc @ONLY)
tadell_module(core
  LIBS spdlog::spdlog nlohmann_json::nlohmann_json Threads::Threads
  SOURCES ${CMAKE_CURRENT_BINARY_DIR}/version.cc)
target_compile_definitions(tadell_core PUBLIC EIGEN_MPL2_ONLY
  PRIVATE TADELL_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
tadell_module(config DEPS core LIBS yaml-cpp)
tadell_module(domains DEPS config LIBS Eigen3::Eigen)
tadell_module(pg DEPS domains)
tadell_module(sparse DEPS domains)
tadell_module(control DEPS domains)
tadell_module(learners DEPS pg sparse control LIBS nlohmann_json::nlohmann_json)
tadell_module(results DEPS config)
tadell_module(runs DEPS results)
tadell_module(rl DEPS learners runs)
tadell_module(supervised DEPS learners runs LIBS ZLIB::ZLIB)
tadell_module(families DEPS rl supervised)
foreach(module pg learners rl)
  tadell_pch(tadell_${module})
endforeach()

# Every directory of lib/ must be a module above (a new directory without a
# tadell_module line would otherwise be silently left out of the build).
file(GLOB lib_entries LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
  CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(entry IN LISTS lib_entries)
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${entry} AND NOT entry IN_LIST TADELL_MODULES)
    message(FATAL_ERROR "lib/${entry}/ is not a module: add a tadell_module(${entry} DEPS ...) line to lib/CMakeLists.txt")
  endif()
endforeach()

add_library(tadell_lib INTERFACE)
foreach(module IN LISTS TADELL_MODULES)
  target_link_libraries(tadell_lib INTERFACE tadell_${module})
endforeach()
