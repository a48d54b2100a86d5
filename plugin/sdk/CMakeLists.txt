# The plugin SDK: everything a controller author needs, and what
# `cmake --install` ships (component "sdk", docs/abi.md):
#   include/pushbench/controller_abi.h    the C ABI
#   include/pushbench/telemetry_names.h   telemetry channels the host reads
#   include/pushbench/sdk/plugin_glue.hpp C++ class -> ABI table (header only)
#   cmake/PushbenchController.cmake       pushbench_add_controller()
# and, with the controller libraries, the exported package (cmake/PushbenchInstall.cmake,
# included by plugin/CMakeLists.txt so that every pb_add_core_library() library joins it).
add_library(pushbench_abi INTERFACE)
target_include_directories(pushbench_abi INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# The same target name in-tree as the installed SDK gives out of tree.
add_library(pushbench::abi ALIAS pushbench_abi)

include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/PushbenchController.cmake)
