# The metrics of a run (IAE, settling, force estimate) on synthetic logs.
pb_add_test(test_metrics SOURCES test_metrics.cpp LIBS pb_host_core)

# The walking metrics on synthetic walks (pb_host_core only).
pb_add_test(test_walking_metrics SOURCES test_walking_metrics.cpp LIBS pb_host_core)

# The walking metrics in closed loop: valkyrie_walk under wblc_fixed against its own log.
if(TARGET wblc_fixed)
  pb_add_test(test_walking_run SOURCES test_walking_run.cpp LIBS pb_host DEPENDS wblc_fixed TIMEOUT 180)
endif()

# The run log (formats, determinism with wall-clock channels apart, no allocation
# per tick, write failures, export, rerunnable run folders).
find_package(HDF5 REQUIRED COMPONENTS C)  # the test reads the attributes itself
pb_add_test(test_log SOURCES test_log.cpp LIBS pb_test_alloc_counter pb_host HDF5::HDF5
            DEPENDS pushbench joint_pd wblc_fixed wblc_adaptive TIMEOUT 180)
