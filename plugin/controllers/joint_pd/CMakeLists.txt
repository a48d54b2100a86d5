# joint_pd: the reference plugin. This file works in the pushbench tree and,
# unchanged, as a standalone project against an installed SDK:
#   cmake -S plugin/controllers/joint_pd -B build-pd -DCMAKE_PREFIX_PATH=<prefix>
#   cmake --build build-pd      # -> build-pd/plugins/joint_pd.so
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.22)
  project(joint_pd LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release)
  endif()
  find_package(pushbench 1.0 REQUIRED)   # ABI major 1: pushbench::abi + pushbench_add_controller()
  find_package(yaml-cpp REQUIRED)
endif()

pushbench_add_controller(joint_pd joint_pd.cpp)
target_link_libraries(joint_pd PRIVATE yaml-cpp)
target_compile_options(joint_pd PRIVATE -Wall -Wextra)
