# Controller side: the SDK (ABI header, glue, CMake helper), the URDF check, the rigid-body model, the QP solvers, the
# WBLC core and the controller plugins built on them.

# pb_add_core_library(NAME SOURCE...): one of the controller-side static libraries, its public
# headers in the calling folder's include/ (position-independent like every target here, since
# the plugins link them into shared objects). Every one is also an SDK component: pb_X is
# pushbench::X in the tree and out of it (installed and exported, plugin/sdk/cmake/PushbenchInstall.cmake).
include(${CMAKE_CURRENT_SOURCE_DIR}/sdk/cmake/PushbenchInstall.cmake)
function(pb_add_core_library name)
  add_library(${name} STATIC ${ARGN})
  target_include_directories(${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  pushbench_export_core_library(${name} ${CMAKE_CURRENT_SOURCE_DIR}/include)
endfunction()

foreach(sub sdk urdf model qp locomotion wblc adaptation controllers)
  add_subdirectory(${sub})
endforeach()

# After every core library has its links: the exported package (which
# dependencies each component needs follows from those links).
pushbench_install_sdk()
