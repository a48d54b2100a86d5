# Run with cmake -P: build the out-of-tree WBLC variant (sdk_wblc/, which links
# pushbench::wblc through find_package(pushbench COMPONENTS wblc)) against the SDK
# package, either installed (PACKAGE=installed: `cmake --install --component sdk`
# to a temporary prefix) or straight from the build tree (PACKAGE=build_tree:
# -Dpushbench_DIR=<build>/lib/cmake/pushbench, nothing installed), then run it in
# the host for a short run and check from its log that its own gains were in use.
# Also checks that the package version is the ABI version of controller_abi.h
# and that another major, a newer minor and an unknown component are refused.
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})

function(pb_run what)
  execute_process(COMMAND ${ARGN} OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
  if(rc)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(pb_out "${out}" PARENT_SCOPE)
endfunction()

# The ABI version the package must carry.
file(STRINGS ${ABI_HEADER} abi_lines REGEX "^#define PB_ABI_(MAJOR|MINOR) [0-9]+$")
string(REGEX MATCH "PB_ABI_MAJOR ([0-9]+)" _ "${abi_lines}")
set(major ${CMAKE_MATCH_1})
string(REGEX MATCH "PB_ABI_MINOR ([0-9]+)" _ "${abi_lines}")
set(minor ${CMAKE_MATCH_1})

if(PACKAGE STREQUAL "installed")
  set(prefix ${WORK_DIR}/prefix)
  pb_run("sdk install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --component sdk --prefix ${prefix})
  foreach(f include/pushbench/wblc/wblc.hpp include/pushbench/model/model.hpp include/pushbench/qp/qp.hpp
            include/pushbench/locomotion/walking_generator.hpp include/pushbench/adaptation/adaptation.hpp)
    if(NOT EXISTS ${prefix}/${f})
      message(FATAL_ERROR "sdk install lacks ${f}")
    endif()
  endforeach()
  set(find_args -DCMAKE_PREFIX_PATH=${prefix})
  set(package_dir_pattern "^${prefix}/")
elseif(PACKAGE STREQUAL "build_tree")
  set(find_args -Dpushbench_DIR=${BUILD_DIR}/lib/cmake/pushbench)
  set(package_dir_pattern "^${BUILD_DIR}/lib/cmake/pushbench$")
else()
  message(FATAL_ERROR "PACKAGE must be installed or build_tree, not '${PACKAGE}'")
endif()
# A fresh project: only the package given by find_args is visible (no package registry).
set(configure ${CMAKE_COMMAND} -S ${SOURCE_DIR} -DCMAKE_BUILD_TYPE=Release
              -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF ${find_args})

# Another ABI major, or a newer minor, is refused at configure time.
math(EXPR next_major "${major} + 1")
math(EXPR next_minor "${minor} + 1")
foreach(wanted ${next_major}.0 ${major}.${next_minor})
  execute_process(COMMAND ${configure} -B ${WORK_DIR}/refused-${wanted} -DPB_SDK_VERSION=${wanted}
                  OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
  if(NOT rc OR NOT err MATCHES "version: ${major}\\.${minor}")
    message(FATAL_ERROR "find_package(pushbench ${wanted}) against ABI ${major}.${minor} was not refused (${rc}):\n${out}\n${err}")
  endif()
endforeach()

# A component the SDK does not have is refused, and named.
execute_process(COMMAND ${configure} -B ${WORK_DIR}/refused-component -DPB_SDK_COMPONENT=wblcc
                OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
if(NOT rc OR NOT err MATCHES "no component 'wblcc'")
  message(FATAL_ERROR "find_package(pushbench COMPONENTS wblcc) was not refused by name (${rc}):\n${out}\n${err}")
endif()

pb_run("out-of-tree configure" ${configure} -B ${WORK_DIR}/build -DPB_SDK_VERSION=${major}.${minor})
if(NOT pb_out MATCHES "pushbench package ${major}\\.${minor}, ABI ${major}\\.${minor}")
  message(FATAL_ERROR "the package version is not the ABI version ${major}.${minor}:\n${pb_out}")
endif()
file(STRINGS ${WORK_DIR}/build/CMakeCache.txt dir_line REGEX "^pushbench_DIR:")
string(REGEX REPLACE "^[^=]*=" "" package_dir "${dir_line}")
if(NOT package_dir MATCHES "${package_dir_pattern}")
  message(FATAL_ERROR "the out-of-tree project found the package in ${package_dir}, not the one under test")
endif()
pb_run("out-of-tree build" ${CMAKE_COMMAND} --build ${WORK_DIR}/build -j2)
set(plugin ${WORK_DIR}/build/plugins/wblc_critical.so)
if(NOT EXISTS ${plugin})
  message(FATAL_ERROR "out-of-tree build did not produce ${plugin}")
endif()

# A short run with K_p^h = 100 everywhere, so the variant's K_d^h = 2 sqrt(K_p^h) is
# exactly 20 (the configuration's K_d^h is 10).
set(run ${WORK_DIR}/run)
pb_run("pushbench run" ${PUSHBENCH} run ${SCENARIO} --controller ${plugin} --quiet --out ${run}
       --set duration=0.1 --set controller.qp.kp_h=100)
file(READ ${run}/summary.json summary)
if(NOT summary MATCHES "\"controller\": {[^}]*\"name\": \"wblc_critical\"" OR NOT summary MATCHES "\"outcome\": *\"completed\"")
  message(FATAL_ERROR "the run of the out-of-tree plugin did not complete as wblc_critical:\n${summary}")
endif()
pb_run("pushbench export" ${PUSHBENCH} export ${run} --csv --channels "tm.gain.k*_h.*" --from 0.05 --to 0.05
       --out ${WORK_DIR}/gains.csv)
file(STRINGS ${WORK_DIR}/gains.csv rows)
list(LENGTH rows n)
if(NOT n EQUAL 2)
  message(FATAL_ERROR "gains.csv: expected a header and one row, got ${n} lines")
endif()
list(GET rows 0 header)
list(GET rows 1 row)
string(REPLACE "," ";" names "${header}")
string(REPLACE "," ";" values "${row}")
set(checked 0)
foreach(name value IN ZIP_LISTS names values)
  if(name MATCHES "kp_h")
    set(expected 100)
  elseif(name MATCHES "kd_h")
    set(expected 20)
  else()
    continue()
  endif()
  if(NOT value STREQUAL expected)
    message(FATAL_ERROR "${name} = ${value}, expected ${expected} (the variant's gains were not in use)")
  endif()
  math(EXPR checked "${checked} + 1")
endforeach()
if(checked LESS 2)
  message(FATAL_ERROR "gains.csv holds no gain channels: ${header}")
endif()
message(STATUS "wblc_critical (${PACKAGE} SDK ${major}.${minor}): ran, ${checked} gain channels as computed in code")
