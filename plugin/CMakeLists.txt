# Controller side: the ABI header, the rigid-body model, the QP solvers, the
# WBLC core and the controller plugins built on them.
add_library(pushbench_abi INTERFACE)
target_include_directories(pushbench_abi INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

foreach(sub model qp locomotion wblc adaptation controllers)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
