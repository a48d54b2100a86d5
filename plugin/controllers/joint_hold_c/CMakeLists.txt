# joint_hold_c: the plain-C example plugin (the ABI table written by hand, no C++).
# Works in the pushbench tree and, unchanged, as a standalone C project against an
# installed SDK (or the build tree's package):
#   cmake -S plugin/controllers/joint_hold_c -B build-hold -DCMAKE_PREFIX_PATH=<prefix>
#   cmake --build build-hold    # -> build-hold/plugins/joint_hold_c.so
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.22)
  project(joint_hold_c LANGUAGES C)
  if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release)
  endif()
  find_package(pushbench 1.0 REQUIRED)   # ABI major 1: pushbench::abi + pushbench_add_controller()
endif()

pushbench_add_controller(joint_hold_c joint_hold_c.c)
set_target_properties(joint_hold_c PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_link_libraries(joint_hold_c PRIVATE m)
target_compile_options(joint_hold_c PRIVATE -Wall -Wextra)
