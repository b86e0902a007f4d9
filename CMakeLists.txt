cmake_minimum_required(VERSION 3.22)
project(kecra VERSION 0.1.0 DESCRIPTION "KECRA benchmark harness: dual-UR5e MuJoCo scene, perception, LLM agent" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(KECRA_WERROR "Treat compiler warnings as errors" OFF)
option(KECRA_BUILD_TESTS "Build the test suite" ON)
option(KECRA_BUILD_BENCH "Build the benchmarks under bench/" ON)
option(KECRA_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer (clang or GCC; scripts/sanitize.sh)" OFF)
option(KECRA_FUZZ "Build the libFuzzer targets under fuzz/ (clang; implies KECRA_SANITIZE and adds fuzzer coverage)" OFF)
set(KECRA_SKIP_COMPONENTS "" CACHE STRING "Components (folders under src/ and tests/) left out of this build, e.g. \"llm;perception\"")
set(KECRA_GL_BACKEND "osmesa" CACHE STRING "Off-screen OpenGL backend: osmesa (CPU, default) or egl (GPU or surfaceless Mesa)")
set_property(CACHE KECRA_GL_BACKEND PROPERTY STRINGS osmesa egl)
if(NOT KECRA_GL_BACKEND MATCHES "^(osmesa|egl)$")
  message(FATAL_ERROR "KECRA_GL_BACKEND must be osmesa or egl, not '${KECRA_GL_BACKEND}'")
endif()

include(cmake/Dependencies.cmake)

if(KECRA_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "KECRA_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
  endif()
  # libFuzzer's coverage in every kecra object. Executables other than the fuzz targets (the
  # tests, kecra) link without libFuzzer: the AddressSanitizer runtime has do-nothing weak
  # definitions of the coverage callbacks, so one build folder gives both (scripts/sanitize.sh).
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(KECRA_SANITIZE OR KECRA_FUZZ)
  # Both sanitizers in every kecra object and executable; undefined behaviour aborts, like an
  # AddressSanitizer report, instead of printing and going on. Line tables (at least) so that
  # reports name files and lines, whatever the build type.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    set(_kecra_line_tables -gline-tables-only)
  else()
    set(_kecra_line_tables -g1)
  endif()
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer ${_kecra_line_tables})
  add_link_options(-fsanitize=address,undefined)
endif()

# Flags every kecra target compiles with.
add_library(kecra_options INTERFACE)
target_compile_options(kecra_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
if(KECRA_WERROR)
  target_compile_options(kecra_options INTERFACE -Werror)
endif()
target_include_directories(kecra_options INTERFACE
  ${PROJECT_SOURCE_DIR}/include ${PROJECT_BINARY_DIR}/include)

# Where the executables find assets/ and scenarios/ when KECRA_DATA_DIR is not set.
set(KECRA_SOURCE_DATA_DIR "${PROJECT_SOURCE_DIR}")
execute_process(COMMAND git -C "${PROJECT_SOURCE_DIR}" rev-parse --short HEAD
  OUTPUT_VARIABLE KECRA_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT KECRA_GIT_REVISION)
  set(KECRA_GIT_REVISION "unknown")
endif()
# Re-configure when HEAD moves (a commit, a checkout), so that the revision every binary and
# benchmark prints is the one it was built from, not the one of the first configure.
execute_process(COMMAND git -C "${PROJECT_SOURCE_DIR}" rev-parse --absolute-git-dir
  OUTPUT_VARIABLE KECRA_GIT_DIR OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(KECRA_GIT_DIR AND EXISTS "${KECRA_GIT_DIR}/HEAD")
  set(_kecra_git_watch "${KECRA_GIT_DIR}/HEAD")
  execute_process(COMMAND git -C "${PROJECT_SOURCE_DIR}" symbolic-ref -q HEAD
    OUTPUT_VARIABLE _kecra_git_ref OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  foreach(file "${_kecra_git_ref}" packed-refs)
    if(file AND EXISTS "${KECRA_GIT_DIR}/${file}")
      list(APPEND _kecra_git_watch "${KECRA_GIT_DIR}/${file}")
    endif()
  endforeach()
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_kecra_git_watch})
endif()
configure_file(include/kecra/core/build_info.hpp.in include/kecra/core/build_info.hpp @ONLY)

add_subdirectory(src)

if(KECRA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(KECRA_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(KECRA_FUZZ)
  add_subdirectory(fuzz)
endif()
