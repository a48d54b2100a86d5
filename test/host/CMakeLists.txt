# The threshold search is pure (pb_host_core): synthetic outcome functions.
add_executable(test_threshold test_threshold.cpp)
target_link_libraries(test_threshold PRIVATE pb_host_core GTest::gtest_main)
gtest_discover_tests(test_threshold DISCOVERY_MODE PRE_TEST)

# The walking metrics on synthetic walks (pb_host_core only).
add_executable(test_walking_metrics test_walking_metrics.cpp)
target_link_libraries(test_walking_metrics PRIVATE pb_host_core GTest::gtest_main)
gtest_discover_tests(test_walking_metrics DISCOVERY_MODE PRE_TEST)

# The walking metrics in closed loop: valkyrie_walk under wblc_fixed against its own log.
if(TARGET wblc_fixed)
  add_executable(test_walking_run test_walking_run.cpp)
  target_link_libraries(test_walking_run PRIVATE pb_host pb_test_common GTest::gtest_main)
  target_compile_definitions(test_walking_run PRIVATE PB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(test_walking_run wblc_fixed)
  gtest_discover_tests(test_walking_run DISCOVERY_MODE PRE_TEST PROPERTIES TIMEOUT 180)
endif()

# The trajectory export of `pushbench view` and the SVG writer need only pb_host_core.
add_executable(test_trajectory test_trajectory.cpp test_svg_plot.cpp)
target_link_libraries(test_trajectory PRIVATE pb_host_core GTest::gtest_main)
gtest_discover_tests(test_trajectory DISCOVERY_MODE PRE_TEST PROPERTIES TIMEOUT 60)

# Runs of the Draco2 scenarios through the whole host: hang/fall outcomes,
# determinism, fall detection reasons, controller failures and crashes.
add_executable(test_host test_host.cpp)
target_link_libraries(test_host PRIVATE pb_host pb_test_common GTest::gtest_main)
target_compile_definitions(test_host PRIVATE
  PB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PB_TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/test-plugins"
  PB_PUSHBENCH="$<TARGET_FILE:pushbench>")
add_dependencies(test_host pushbench joint_pd)
if(TARGET pb_test_plugins)
  add_dependencies(test_host pb_test_plugins)
endif()
gtest_discover_tests(test_host DISCOVERY_MODE PRE_TEST PROPERTIES TIMEOUT 120)

# The examples shown by `--help` and docs/cli.md, run (short) through the executable.
add_executable(test_cli_examples test_cli_examples.cpp)
target_link_libraries(test_cli_examples PRIVATE pb_test_common GTest::gtest_main)
target_compile_definitions(test_cli_examples PRIVATE PB_SOURCE_DIR="${PROJECT_SOURCE_DIR}" PB_PUSHBENCH="$<TARGET_FILE:pushbench>")
add_dependencies(test_cli_examples pushbench joint_pd wblc_fixed wblc_adaptive)
gtest_discover_tests(test_cli_examples DISCOVERY_MODE PRE_TEST PROPERTIES TIMEOUT 300)

# The error rule: a table of bad inputs, each error naming its origin, exit 2.
add_executable(test_cli_errors test_cli_errors.cpp)
target_link_libraries(test_cli_errors PRIVATE pb_test_common GTest::gtest_main)
target_compile_definitions(test_cli_errors PRIVATE PB_SOURCE_DIR="${PROJECT_SOURCE_DIR}" PB_PUSHBENCH="$<TARGET_FILE:pushbench>")
add_dependencies(test_cli_errors pushbench joint_pd wblc_fixed wblc_adaptive)
gtest_discover_tests(test_cli_errors DISCOVERY_MODE PRE_TEST PROPERTIES TIMEOUT 120)

# The run log (formats, determinism with wall-clock channels apart, no allocation
# per tick, write failures, export, rerunnable run folders).
find_package(HDF5 REQUIRED COMPONENTS C)  # the test reads the attributes itself
add_executable(test_log test_log.cpp)
target_link_libraries(test_log PRIVATE pb_test_alloc_counter pb_host pb_test_common HDF5::HDF5 GTest::gtest_main)
target_compile_definitions(test_log PRIVATE PB_SOURCE_DIR="${PROJECT_SOURCE_DIR}" PB_PUSHBENCH="$<TARGET_FILE:pushbench>")
add_dependencies(test_log pushbench joint_pd wblc_fixed wblc_adaptive)
gtest_discover_tests(test_log DISCOVERY_MODE PRE_TEST PROPERTIES TIMEOUT 180)

# `pushbench campaign` through the executable (local executor), its file format and statistics.
add_executable(test_campaign test_campaign.cpp)
target_link_libraries(test_campaign PRIVATE pb_host GTest::gtest_main)
target_compile_definitions(test_campaign PRIVATE
  PB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PB_TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/test-plugins"
  PB_PUSHBENCH="$<TARGET_FILE:pushbench>")
add_dependencies(test_campaign pushbench joint_pd)
if(TARGET pb_test_plugins)
  add_dependencies(test_campaign pb_test_plugins)
endif()
gtest_discover_tests(test_campaign DISCOVERY_MODE PRE_TEST PROPERTIES TIMEOUT 120)

# The Slurm executor against a single-node cluster that the fixture starts and stops
# (scripts/slurm-local; skipped without slurm-wlm unless PUSHBENCH_REQUIRE_SLURM=1).
set(PB_SLURM_DIR ${CMAKE_BINARY_DIR}/slurm-local)
add_test(NAME campaign_slurm_start COMMAND ${PROJECT_SOURCE_DIR}/scripts/slurm-local start --if-available)
add_test(NAME campaign_slurm_stop COMMAND ${PROJECT_SOURCE_DIR}/scripts/slurm-local stop)
set_tests_properties(campaign_slurm_start PROPERTIES FIXTURES_SETUP slurm ENVIRONMENT "PUSHBENCH_SLURM_DIR=${PB_SLURM_DIR}")
set_tests_properties(campaign_slurm_stop PROPERTIES FIXTURES_CLEANUP slurm ENVIRONMENT "PUSHBENCH_SLURM_DIR=${PB_SLURM_DIR}")
add_executable(test_campaign_slurm test_campaign_slurm.cpp)
target_link_libraries(test_campaign_slurm PRIVATE GTest::gtest_main)
target_compile_definitions(test_campaign_slurm PRIVATE PB_SOURCE_DIR="${PROJECT_SOURCE_DIR}" PB_PUSHBENCH="$<TARGET_FILE:pushbench>")
add_dependencies(test_campaign_slurm pushbench joint_pd)
gtest_discover_tests(test_campaign_slurm DISCOVERY_MODE PRE_TEST PROPERTIES TIMEOUT 120 FIXTURES_REQUIRED slurm
                     ENVIRONMENT "SLURM_CONF=${PB_SLURM_DIR}/slurm.conf")

# `pushbench tune`: its file, the scaling, the NLopt driver and resume through a stub
# evaluator, and one small real tune through the executable.
add_executable(test_tune test_tune.cpp)
target_link_libraries(test_tune PRIVATE pb_host GTest::gtest_main)
target_compile_definitions(test_tune PRIVATE PB_SOURCE_DIR="${PROJECT_SOURCE_DIR}" PB_PUSHBENCH="$<TARGET_FILE:pushbench>")
add_dependencies(test_tune pushbench joint_pd)
gtest_discover_tests(test_tune DISCOVERY_MODE PRE_TEST PROPERTIES TIMEOUT 120)
