# One folder per area (the host's: one per layer of world/host, test/host/<layer>/; the
# CLI's: test/cli/); each registers its test binaries with ctest through pb_add_test().
include(GoogleTest)

# pb_add_test(NAME SOURCES src... [LIBS lib...] [DEPENDS target...] [DEFINES def...]
#             [TIMEOUT s] [DISCOVERY_TIMEOUT s] [PROPERTIES key value...] [EXPORTS])
# A GoogleTest binary (GTest::gtest_main), its suites discovered by ctest when they run.
# Every test finds the source tree as PB_SOURCE_DIR and the shared helpers of test/common/.
# TIMEOUT and PROPERTIES go to every discovered test (gtest_discover_tests).
# DEPENDS: targets built first, each only if the build has it; `pushbench` among them also
# defines PB_PUSHBENCH (the executable), `pb_test_plugins` PB_TEST_PLUGIN_DIR (their folder).
# EXPORTS: the executable exports its symbols (the allocation counter's malloc, test/common/alloc_counter.hpp).
function(pb_add_test name)
  cmake_parse_arguments(PARSE_ARGV 1 T "EXPORTS" "TIMEOUT;DISCOVERY_TIMEOUT" "SOURCES;LIBS;DEPENDS;DEFINES;PROPERTIES")
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} pb_test_common GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE PB_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ${T_DEFINES})
  foreach(dep IN LISTS T_DEPENDS)
    if(TARGET ${dep})
      add_dependencies(${name} ${dep})
    endif()
  endforeach()
  if("pushbench" IN_LIST T_DEPENDS)
    target_compile_definitions(${name} PRIVATE PB_PUSHBENCH="$<TARGET_FILE:pushbench>")
  endif()
  if("pb_test_plugins" IN_LIST T_DEPENDS)
    target_compile_definitions(${name} PRIVATE PB_TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/test-plugins")
  endif()
  if(T_EXPORTS)
    set_target_properties(${name} PROPERTIES ENABLE_EXPORTS ON)
  endif()
  set(discover DISCOVERY_MODE PRE_TEST)
  if(T_DISCOVERY_TIMEOUT)
    list(APPEND discover DISCOVERY_TIMEOUT ${T_DISCOVERY_TIMEOUT})
  endif()
  set(properties ${T_PROPERTIES})
  if(T_TIMEOUT)
    list(APPEND properties TIMEOUT ${T_TIMEOUT})
  endif()
  if(properties)
    list(APPEND discover PROPERTIES ${properties})
  endif()
  gtest_discover_tests(${name} ${discover})
endfunction()

foreach(sub common abi config urdf world host cli fault model qp robots wblc adaptive locomotion viewer docs)
  add_subdirectory(${sub})
endforeach()
