cmake_minimum_required(VERSION 3.22)
# The version is part of every result's provenance (meta.json): 0.2.0 changed
# the random numbers (per-episode streams, the ziggurat normal; docs/performance.md);
# 0.2.1 times the runtime study with its thread's CPU clock (no other number moved).
# 0.3.0 is the faithful reproduction: new shipped settings chosen on the
# tuning tasks, the feature-subset study's k = |subset| + 1, and new result fields
# (spectral radius, unstable fraction, IQM, probability of improvement).
# 0.4.0 adds the 30-trial verdicts, descriptor_ridge and the zero-shot guard.
# 0.5.0 fits the supervised preprocessing on training rows only, leaves the
# intercept unpenalised and makes the coupling scale-free (supervised results
# regenerated; the RL numbers are unchanged).
project(tadell VERSION 0.5.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TADELL_WERROR "Treat compiler warnings as errors" OFF)
option(TADELL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TADELL_BUILD_TESTS "Build the unit tests" ON)
option(TADELL_BUILD_BENCH "Build the Google Benchmark benchmarks" ON)
option(TADELL_BUILD_PYTHON "Build the tadell Python module (python/; needs pybind11, skipped without it)" ON)
option(TADELL_PCH "Precompile the third-party headers of the heavy targets (about a third off a clean build)" ON)

# The third-party headers nearly every file of lib/experiment, lib/learners,
# lib/pg and the tests parses (Eigen, nlohmann-json, spdlog): precompiled
# once per target instead of once per file. tadell_pch(TARGET [EXTRA ...]).
function(tadell_pch target)
  if(TADELL_PCH)
    target_precompile_headers(${target} PRIVATE <Eigen/Dense> <nlohmann/json.hpp> <spdlog/spdlog.h>
      <algorithm> <functional> <map> <memory> <optional> <string> <vector> ${ARGN})
  endif()
endfunction()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)

option(TADELL_NATIVE "Build for this machine's CPU (-march=native): faster rollouts, but results can differ in the last bits from the portable build (FMA contraction) and the binary may not run elsewhere" OFF)
# Everything (library, apps, tests, bench) is built with -fno-math-errno:
# sqrt becomes one instruction and vectorises in the lock-step rollouts
# (core/lanes.h); it changes no number, only that libm no longer sets errno,
# which nothing reads.
add_compile_options(-fno-math-errno)
# -ffp-contract=off: no fused multiply-adds, which GCC would otherwise form
# differently in scalar and in vector code and for different targets. The
# rollout kernels compiled for AVX2 and AVX-512 (core/kernel.h,
# domains/domain_impl.h) give the sse2 kernel's bits only with it; in code for
# the portable target it changes nothing (x86-64 without -march has no FMA).
add_compile_options(-ffp-contract=off)
if(TADELL_NATIVE)
  # Every lock-step width and kernel still gives the same bits, but results can
  # differ from the portable build: Eigen's wider packets sum in another order
  # (docs/performance.md).
  add_compile_options(-march=native)
endif()

add_library(tadell_warnings INTERFACE)
# -Wno-psabi: GCC notes that 32- and 64-byte vector arguments would be passed
# differently by AVX builds; the lane types (core/lanes.h) never cross a
# boundary between differently compiled code.
target_compile_options(tadell_warnings INTERFACE -Wall -Wextra -Wpedantic -Wno-psabi)
if(TADELL_WERROR)
  target_compile_options(tadell_warnings INTERFACE -Werror)
endif()
if(TADELL_SANITIZE)
  target_compile_options(tadell_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_link_options(tadell_warnings INTERFACE -fsanitize=address,undefined)
endif()

# Version and git revision, baked in at configure time (meta.json, --version).
execute_process(COMMAND git rev-parse --short=12 HEAD
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} OUTPUT_VARIABLE TADELL_GIT_REVISION
  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE git_rc)
if(NOT git_rc EQUAL 0 OR TADELL_GIT_REVISION STREQUAL "")
  set(TADELL_GIT_REVISION "unknown")
else()
  execute_process(COMMAND git status --porcelain --untracked-files=no
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} OUTPUT_VARIABLE git_dirty ERROR_QUIET)
  if(NOT git_dirty STREQUAL "")
    set(TADELL_GIT_REVISION "${TADELL_GIT_REVISION}-dirty")
  endif()
endif()

# The Python module (python/) is a shared library over the same static
# libraries as the CLI, so those are compiled position-independent; with
# -fno-semantic-interposition GCC still inlines and optimises their calls
# exactly as without -fPIC (the CLI's numbers are the same bits either way).
# Not in the sanitizer build: a sanitized module would need the sanitizer
# runtimes preloaded into the interpreter, and the Python tests are skipped
# there anyway.
set(TADELL_PYTHON_MODULE OFF)
if(TADELL_BUILD_PYTHON AND TADELL_SANITIZE)
  message(STATUS "Python module: not built in the sanitizer build")
elseif(TADELL_BUILD_PYTHON)
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)  # Debian's, with numpy and pandas (README)
  endif()
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.6 CONFIG QUIET)
  if(pybind11_FOUND)
    set(TADELL_PYTHON_MODULE ON)
    set(CMAKE_POSITION_INDEPENDENT_CODE ON)
    add_compile_options(-fno-semantic-interposition)
  else()
    message(STATUS "Python module: pybind11 not found, python/ is skipped "
      "(Debian: apt-get install pybind11-dev python3-dev, or scripts/install-deps.sh)")
  endif()
endif()

add_subdirectory(lib)
add_subdirectory(apps)
if(TADELL_PYTHON_MODULE)
  add_subdirectory(python)
endif()
enable_testing()  # also for bench/'s bench_smoke when the tests are off
if(TADELL_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(TADELL_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  else()
    message(STATUS "Google Benchmark not found: bench/ is skipped")
  endif()
endif()
