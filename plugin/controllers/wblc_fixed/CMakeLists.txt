# wblc_fixed plugin: the fixed-gain WBLC (pb_wblc) behind the C ABI.
pushbench_add_controller(wblc_fixed wblc_fixed.cpp)
target_link_libraries(wblc_fixed PRIVATE pb_wblc)
