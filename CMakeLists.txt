cmake_minimum_required(VERSION 3.22)
project(mcop VERSION 0.1.0 LANGUAGES CXX)

# ---- options -------------------------------------------------------------
option(MCOP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MCOP_BUILD_TESTS "Build the unit tests" ON)
option(MCOP_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(MCOP_BUILD_SANDBOX "Build the sandbox executable" ON)
# OpenMP: ShootingProblem::setThreads(n) evaluates the knots on n threads (1 by default, at run
# time); without OpenMP (or this option off) setThreads(n > 1) is an error.
option(MCOP_OPENMP "Allow evaluating the knots of shooting problems in parallel (OpenMP)" ON)
# -march=native (AVX2 + FMA on this machine class): for a separate build directory whose benchmark
# runs are compared only with each other, never with the anchors (taken with the default flags).
option(MCOP_NATIVE "Build for this machine's instruction set (-march=native)" OFF)
# libFuzzer targets (tests/fuzz): clang only; every target is built with coverage instrumentation
# (-fsanitize=fuzzer-no-link), the fuzzers link libFuzzer. Use with MCOP_SANITIZE=ON (scripts/sanitize).
option(MCOP_FUZZ "Build the libFuzzer targets of tests/fuzz (clang)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)

add_compile_options(-Wall -Wextra)
if(MCOP_NATIVE)
  add_compile_options(-march=native)
endif()
if(MCOP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(MCOP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "MCOP_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  # coverage only where the input's structure shows (parsers, builders, the server): not in the
  # numerical kernels nor the unit tests (tests/fuzz/coverage_ignore.txt says why)
  add_compile_options(-fsanitize=fuzzer-no-link
                      -fsanitize-coverage-ignorelist=${PROJECT_SOURCE_DIR}/tests/fuzz/coverage_ignore.txt)
endif()

# ---- dependencies (Debian 12 packages; scripts/setup installs them) -------
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
pkg_check_modules(TINYXML2 REQUIRED IMPORTED_TARGET tinyxml2)

# Where the project's data lives, for executables run from the build tree.
set(MCOP_SOURCE_DIR ${PROJECT_SOURCE_DIR})
set(MCOP_SHARED_DIR ${PROJECT_SOURCE_DIR}/../shared)

add_subdirectory(lib)
if(MCOP_BUILD_SANDBOX)
  add_subdirectory(sandbox)
endif()
# The browser viewer (web/, vite): built when npm is found, unless MCOP_BUILD_WEB=OFF.
find_program(MCOP_NPM_FOUND npm)
if(MCOP_NPM_FOUND)
  set(_mcop_web_default ON)
else()
  set(_mcop_web_default OFF)
endif()
option(MCOP_BUILD_WEB "Build the browser viewer (needs node and npm)" ${_mcop_web_default})
if(MCOP_BUILD_WEB)
  if(MCOP_BUILD_TESTS OR MCOP_BUILD_BENCH)
    enable_testing()
  endif()
  # its CMake files go to web-build/: build/web is the bundle, emptied by each vite build
  add_subdirectory(web ${PROJECT_BINARY_DIR}/web-build)
elseif(MCOP_BUILD_SANDBOX)
  message(STATUS "npm not found: the web viewer is not built (sandbox serve answers the API only)")
endif()
if(MCOP_BUILD_TESTS OR MCOP_BUILD_BENCH)
  enable_testing()
  add_subdirectory(tests)
endif()
