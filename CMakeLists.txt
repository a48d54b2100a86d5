cmake_minimum_required(VERSION 3.22)
project(pushbench VERSION 0.1.0 LANGUAGES C CXX)

# Release by default: controller timing is part of what this project measures.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)   # the core libraries are linked into plugins
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Everything is hidden unless a header marks it PB_EXPORT: a plugin exports its entry symbol only.
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_C_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)

option(PUSHBENCH_BUILD_TESTS "Build the GoogleTest suite" ON)
option(PUSHBENCH_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)
option(PUSHBENCH_ORACLE_TESTS "Build the tests that compare the model with DART (needs libdart-dev)" ON)
option(PUSHBENCH_FUZZ "Build the libFuzzer targets in test/fuzz (clang; scripts/fuzz)" OFF)

add_compile_options(-Wall -Wextra)

include(GNUInstallDirs)
find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(NLopt REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
pkg_check_modules(TINYXML REQUIRED IMPORTED_TARGET tinyxml)
find_package(Threads REQUIRED)
# GLPK (Debian libglpk-dev) solves the linear program of the LIP push bound
# (pb_lip_bound, `pushbench bound`). It ships no CMake or pkg-config file.
find_path(GLPK_INCLUDE_DIR glpk.h)
find_library(GLPK_LIBRARY glpk)
if(NOT GLPK_INCLUDE_DIR OR NOT GLPK_LIBRARY)
  message(FATAL_ERROR "GLPK not found (glpk.h and libglpk): install libglpk-dev (scripts/setup does); "
                      "the LIP push bound (pushbench bound) needs it")
endif()
add_library(GLPK::GLPK UNKNOWN IMPORTED)
set_target_properties(GLPK::GLPK PROPERTIES IMPORTED_LOCATION ${GLPK_LIBRARY} INTERFACE_INCLUDE_DIRECTORIES ${GLPK_INCLUDE_DIR})

# Where the build puts plugins, so `pushbench run --controller NAME` finds them.
set(PUSHBENCH_PLUGIN_DIR ${CMAKE_BINARY_DIR}/plugins)
set(PUSHBENCH_INSTALL_PLUGIN_DIR ${CMAKE_INSTALL_LIBDIR}/pushbench/plugins)

# Sub-projects, in dependency order.
foreach(sub plugin world)
  add_subdirectory(${sub})
endforeach()

if(PUSHBENCH_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  add_subdirectory(test)
endif()
if(PUSHBENCH_FUZZ)
  add_subdirectory(test/fuzz)
endif()
if(PUSHBENCH_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
