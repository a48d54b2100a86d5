# wblc_adaptive plugin: pb_wblc + pb_adaptation behind the C ABI.
if(NOT TARGET pb_wblc OR NOT TARGET pb_adaptation)
  return()
endif()
# The controller class as a static library, so that the tests and the
# benchmark can drive it without dlopen.
add_library(wblc_adaptive_core STATIC adaptive_controller.cpp)
target_include_directories(wblc_adaptive_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(wblc_adaptive_core PUBLIC pb_wblc pb_adaptation PRIVATE yaml-cpp)

if(COMMAND pushbench_add_controller)
  pushbench_add_controller(wblc_adaptive wblc_adaptive.cpp)
else()
  add_library(wblc_adaptive MODULE wblc_adaptive.cpp)
  set_target_properties(wblc_adaptive PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${PUSHBENCH_PLUGIN_DIR})
  target_link_options(wblc_adaptive PRIVATE "LINKER:--exclude-libs,ALL" "LINKER:--no-undefined")
endif()
target_link_libraries(wblc_adaptive PRIVATE wblc_adaptive_core)
