# wblc_adaptive plugin: pb_wblc + pb_adaptation behind the C ABI.
# The controller class as a static library, so that the tests and the
# benchmark can drive it without dlopen.
add_library(wblc_adaptive_core STATIC adaptive_controller.cpp)
target_include_directories(wblc_adaptive_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(wblc_adaptive_core PUBLIC pb_wblc pb_adaptation PRIVATE yaml-cpp)

pushbench_add_controller(wblc_adaptive wblc_adaptive.cpp)
target_link_libraries(wblc_adaptive PRIVATE wblc_adaptive_core)
