# test_adaptive: pb_adaptation maths (and, once built, the wblc_adaptive plugin).
# malloc and friends are interposed by test/common/alloc_counter.cpp: export them.
pb_add_test(test_adaptive SOURCES test_adaptation.cpp test_invariance.cpp
            LIBS pb_test_alloc_counter pb_adaptation pb_model yaml-cpp EXPORTS DISCOVERY_TIMEOUT 30)

# The plugin beside wblc_fixed in one process, in a short Draco2 world run.
if(TARGET wblc_adaptive AND TARGET wblc_fixed AND TARGET pb_world_sim)
  pb_add_test(test_adaptive_plugin SOURCES test_adaptive_plugin.cpp
              LIBS pb_test_alloc_counter pb_world_sim pb_adaptation pb_model pushbench_abi yaml-cpp ${CMAKE_DL_LIBS}
              DEFINES PUSHBENCH_PLUGIN_DIR="${PUSHBENCH_PLUGIN_DIR}" DEPENDS wblc_adaptive wblc_fixed EXPORTS DISCOVERY_TIMEOUT 30)
endif()
