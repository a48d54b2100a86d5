# The threshold search is pure (pb_host_core): synthetic outcome functions.
pb_add_test(test_threshold SOURCES test_threshold.cpp LIBS pb_host_core)

# `pushbench campaign` through the executable (local executor), its file format and statistics.
pb_add_test(test_campaign SOURCES test_campaign.cpp LIBS pb_host DEPENDS pushbench joint_pd pb_test_plugins TIMEOUT 120)

# The Slurm executor against a single-node cluster that the fixture starts and stops
# (scripts/slurm-local; skipped without slurm-wlm unless PUSHBENCH_REQUIRE_SLURM=1).
set(PB_SLURM_DIR ${CMAKE_BINARY_DIR}/slurm-local)
add_test(NAME campaign_slurm_start COMMAND ${PROJECT_SOURCE_DIR}/scripts/slurm-local start --if-available)
add_test(NAME campaign_slurm_stop COMMAND ${PROJECT_SOURCE_DIR}/scripts/slurm-local stop)
set_tests_properties(campaign_slurm_start PROPERTIES FIXTURES_SETUP slurm ENVIRONMENT "PUSHBENCH_SLURM_DIR=${PB_SLURM_DIR}")
set_tests_properties(campaign_slurm_stop PROPERTIES FIXTURES_CLEANUP slurm ENVIRONMENT "PUSHBENCH_SLURM_DIR=${PB_SLURM_DIR}")
pb_add_test(test_campaign_slurm SOURCES test_campaign_slurm.cpp DEPENDS pushbench joint_pd TIMEOUT 120
            PROPERTIES FIXTURES_REQUIRED slurm ENVIRONMENT "SLURM_CONF=${PB_SLURM_DIR}/slurm.conf")
