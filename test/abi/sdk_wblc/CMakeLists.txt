# An out-of-tree WBLC variant: a standalone project that reuses the WBLC core
# through the SDK package alone (docs/abi.md "Building a plugin out of tree (the SDK)").
#   cmake -S test/abi/sdk_wblc -B build-crit -DCMAKE_PREFIX_PATH=<prefix>        # installed SDK
#   cmake -S test/abi/sdk_wblc -B build-crit -Dpushbench_DIR=<build>/lib/cmake/pushbench   # build tree
# PB_SDK_VERSION (default 1.1, the oldest ABI this variant needs) is the version asked for and
# PB_SDK_COMPONENT (default wblc) the component, so that a test can check that
# another ABI major and an unknown component are refused.
cmake_minimum_required(VERSION 3.22)
project(wblc_critical LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
if(NOT PB_SDK_VERSION)
  set(PB_SDK_VERSION 1.1)
endif()
if(NOT PB_SDK_COMPONENT)
  set(PB_SDK_COMPONENT wblc)
endif()
find_package(pushbench ${PB_SDK_VERSION} REQUIRED COMPONENTS ${PB_SDK_COMPONENT})
message(STATUS "pushbench package ${pushbench_VERSION}, ABI ${PUSHBENCH_ABI_MAJOR}.${PUSHBENCH_ABI_MINOR}")

pushbench_add_controller(wblc_critical wblc_critical.cpp)
target_link_libraries(wblc_critical PRIVATE pushbench::wblc)
target_compile_options(wblc_critical PRIVATE -Wall -Wextra)
