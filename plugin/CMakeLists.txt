# Controller side: the SDK (ABI header, glue, CMake helper), the URDF check, the rigid-body model, the QP solvers, the
# WBLC core and the controller plugins built on them.

# pb_add_core_library(NAME SOURCE...): one of the controller-side static libraries, its public
# headers in the calling folder's include/ (position-independent like every target here, since
# the plugins link them into shared objects).
function(pb_add_core_library name)
  add_library(${name} STATIC ${ARGN})
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
endfunction()

foreach(sub sdk urdf model qp locomotion wblc adaptation controllers)
  add_subdirectory(${sub})
endforeach()
