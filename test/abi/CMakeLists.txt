# ABI tests: the loader's checks against purpose-built plugins, joint_pd
# through the ABI, and the SDK (install + out-of-tree build of joint_pd).
set(PB_TEST_PLUGIN_DIR ${CMAKE_BINARY_DIR}/test-plugins)

# One C99 source, one behaviour per definition (see test_plugin.c).
set(_pb_test_plugins good wrong_major short_table null_fn empty_name null_table create_fails nan step_error segfault minor0 minor1 minor2 v1_1 hang)
foreach(kind ${_pb_test_plugins})
  set(target pbtest_${kind})
  add_library(${target} MODULE plugins/test_plugin.c)
  string(TOUPPER ${kind} KIND)
  target_compile_definitions(${target} PRIVATE PB_TEST_${KIND} PB_TEST_NAME="pbtest_${kind}")
  if(kind STREQUAL "v1_1")
    # Built against the frozen 1.1 header, found before the current one: an old plugin.
    target_include_directories(${target} BEFORE PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/plugins/abi_1_1)
  endif()
  target_link_libraries(${target} PRIVATE pushbench_abi)
  target_link_libraries(${target} PRIVATE m)
  set_target_properties(${target} PROPERTIES PREFIX "" SUFFIX ".so" C_STANDARD 99 C_STANDARD_REQUIRED ON
                        C_EXTENSIONS OFF LIBRARY_OUTPUT_DIRECTORY ${PB_TEST_PLUGIN_DIR})
  list(APPEND _pb_test_plugin_targets ${target})
endforeach()
add_library(pbtest_not_a_plugin MODULE plugins/not_a_plugin.c)
set_target_properties(pbtest_not_a_plugin PROPERTIES PREFIX "" SUFFIX ".so" LIBRARY_OUTPUT_DIRECTORY ${PB_TEST_PLUGIN_DIR})
add_custom_target(pb_test_plugins DEPENDS ${_pb_test_plugin_targets} pbtest_not_a_plugin)

# Export the counting operator new so that dlopen()ed plugins bind to it.
pb_add_test(test_abi SOURCES test_abi.cpp alloc_count.cpp LIBS pb_host_core EXPORTS
            DEPENDS pb_test_plugins joint_pd joint_hold_c DEFINES PB_PLUGIN_DIR="${PUSHBENCH_PLUGIN_DIR}")

# SDK: install the sdk component to a temporary prefix, build joint_pd's (C++)
# and joint_hold_c's (C) sources out of tree with find_package(pushbench), load the result.
add_executable(pb_load_plugin load_plugin.cpp)
target_link_libraries(pb_load_plugin PRIVATE pb_host_core)
foreach(plugin joint_pd joint_hold_c)
  add_test(NAME abi.sdk_out_of_tree_${plugin}
    COMMAND ${CMAKE_COMMAND}
      -DBUILD_DIR=${CMAKE_BINARY_DIR}
      -DPLUGIN=${plugin}
      -DSOURCE_DIR=${PROJECT_SOURCE_DIR}/plugin/controllers/${plugin}
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/sdk-test-${plugin}
      -DLOADER=$<TARGET_FILE:pb_load_plugin>
      -P ${CMAKE_CURRENT_SOURCE_DIR}/sdk_test.cmake)
  set_tests_properties(abi.sdk_out_of_tree_${plugin} PROPERTIES TIMEOUT 180)
endforeach()

# The controller libraries through the SDK package: an out-of-tree WBLC variant
# (sdk_wblc/) built against the installed SDK and against the build tree, run in the host.
foreach(package installed build_tree)
  add_test(NAME abi.sdk_${package}_wblc_variant
    COMMAND ${CMAKE_COMMAND}
      -DPACKAGE=${package}
      -DBUILD_DIR=${CMAKE_BINARY_DIR}
      -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/sdk_wblc
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/sdk-wblc-${package}
      -DABI_HEADER=${PROJECT_SOURCE_DIR}/plugin/sdk/include/pushbench/controller_abi.h
      -DPUSHBENCH=$<TARGET_FILE:pushbench>
      -DSCENARIO=${PROJECT_SOURCE_DIR}/scenarios/draco2_stand.yaml
      -P ${CMAKE_CURRENT_SOURCE_DIR}/sdk_wblc_test.cmake)
  set_tests_properties(abi.sdk_${package}_wblc_variant PROPERTIES TIMEOUT 300)
endforeach()
