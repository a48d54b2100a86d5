# Install and export rules of the SDK (component "sdk"): the SDK headers, the
# exported targets (pushbench::abi and one pushbench::X per controller library
# pb_X, each a package component), the package config (+ version file) and the
# pushbench_add_controller() helper. The same package is written into the build
# tree (<build>/lib/cmake/pushbench, the install layout), so -Dpushbench_DIR= that
# folder, or CMAKE_PREFIX_PATH=<build>, works without an install. The host binary
# and the plugins install with their own targets (components "host" and "plugins").
include_guard(GLOBAL)
include(CMakePackageConfigHelpers)

# The ABI version, read from the header so there is one source of truth. It is
# the package version: `find_package(pushbench 1.1)` asks for an SDK whose ABI
# has major 1 and at least minor 1 (SameMajorVersion, the host's own rule,
# docs/abi.md "Versioning").
file(STRINGS ${CMAKE_CURRENT_LIST_DIR}/../include/pushbench/controller_abi.h _pb_abi_lines
     REGEX "^#define PB_ABI_(MAJOR|MINOR) [0-9]+$")
foreach(part MAJOR MINOR)
  if(NOT _pb_abi_lines MATCHES "PB_ABI_${part} ([0-9]+)")
    message(FATAL_ERROR "controller_abi.h: no '#define PB_ABI_${part} N' line")
  endif()
  set(PUSHBENCH_ABI_${part} ${CMAKE_MATCH_1})
endforeach()
set(PUSHBENCH_PACKAGE_VERSION ${PUSHBENCH_ABI_MAJOR}.${PUSHBENCH_ABI_MINOR})

set(PUSHBENCH_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/pushbench)
set(PUSHBENCH_BUILD_PACKAGE_DIR ${PROJECT_BINARY_DIR}/${PUSHBENCH_CMAKE_INSTALL_DIR})

# What a consumer must find for each link item of the exported libraries: a
# static library's PRIVATE links are its consumer's links too. <link item>=<dependency>;
# how each dependency is found is written in pushbenchConfig.cmake.in.
set(_pb_sdk_link_dependencies
  Eigen3::Eigen=Eigen3
  yaml-cpp=yaml-cpp
  NLopt::nlopt=NLopt
  PkgConfig::URDFDOM=urdfdom
  PkgConfig::TINYXML=tinyxml
  GLPK::GLPK=GLPK)

# pushbench_export_core_library(pb_X INCLUDE_DIR): pb_X becomes the component X,
# target pushbench::X (an alias in the tree), installed with its headers.
function(pushbench_export_core_library name include_dir)
  if(NOT name MATCHES "^pb_(.+)$")
    message(FATAL_ERROR "pb_add_core_library(${name}): a controller library is named pb_<component>")
  endif()
  set(component ${CMAKE_MATCH_1})
  set_target_properties(${name} PROPERTIES EXPORT_NAME ${component})
  add_library(pushbench::${component} ALIAS ${name})
  install(TARGETS ${name} EXPORT pushbenchTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT sdk)
  install(DIRECTORY ${include_dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT sdk)
  set_property(GLOBAL APPEND PROPERTY PUSHBENCH_CORE_LIBRARIES ${name})
endfunction()

# _pb_component_closure(pb_X OUT_COMPONENTS OUT_DEPENDENCIES): the components
# pb_X needs (itself included) and the external dependencies of all of them.
function(_pb_component_closure name out_components out_dependencies)
  set(todo ${name})
  set(seen "")
  set(components "")
  set(dependencies "")
  while(todo)
    list(POP_FRONT todo lib)
    if(lib IN_LIST seen)
      continue()
    endif()
    list(APPEND seen ${lib})
    get_target_property(links ${lib} LINK_LIBRARIES)
    if(NOT links)
      set(links "")
    endif()
    string(REGEX REPLACE "^pb_" "" component ${lib})
    list(APPEND components ${component})
    foreach(item IN LISTS links)
      if(item STREQUAL "pushbench_abi" OR item STREQUAL "pushbench::abi")
        list(APPEND components abi)
      elseif(TARGET ${item} AND item MATCHES "^pb_")
        get_property(core GLOBAL PROPERTY PUSHBENCH_CORE_LIBRARIES)
        if(NOT item IN_LIST core)
          message(FATAL_ERROR "${lib} links ${item}, which is not a pb_add_core_library() library: the SDK cannot export it")
        endif()
        list(APPEND todo ${item})
      else()
        set(dependency "")
        foreach(entry IN LISTS _pb_sdk_link_dependencies)
          if(entry MATCHES "^(.+)=(.+)$" AND CMAKE_MATCH_1 STREQUAL item)
            set(dependency ${CMAKE_MATCH_2})
          endif()
        endforeach()
        if(NOT dependency)
          message(FATAL_ERROR "${lib} links '${item}', which the SDK package does not know how to find: "
                              "add it to _pb_sdk_link_dependencies (plugin/sdk/cmake/PushbenchInstall.cmake) "
                              "and its find code to pushbenchConfig.cmake.in")
        endif()
        list(APPEND dependencies ${dependency})
      endif()
    endforeach()
  endwhile()
  list(REMOVE_DUPLICATES components)
  list(SORT components)
  list(REMOVE_DUPLICATES dependencies)
  list(SORT dependencies)
  set(${out_components} ${components} PARENT_SCOPE)
  set(${out_dependencies} ${dependencies} PARENT_SCOPE)
endfunction()

# pushbench_install_sdk(): the pushbench::abi target and the SDK headers, the
# exported targets, the config and version files, in the build tree and for the
# install; called once every core library has its links.
function(pushbench_install_sdk)
  set_target_properties(pushbench_abi PROPERTIES EXPORT_NAME abi)
  install(TARGETS pushbench_abi EXPORT pushbenchTargets COMPONENT sdk)
  install(DIRECTORY ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/../include/pushbench
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT sdk)
  install(EXPORT pushbenchTargets NAMESPACE pushbench:: DESTINATION ${PUSHBENCH_CMAKE_INSTALL_DIR} COMPONENT sdk)
  export(EXPORT pushbenchTargets NAMESPACE pushbench:: FILE ${PUSHBENCH_BUILD_PACKAGE_DIR}/pushbenchTargets.cmake)

  get_property(core GLOBAL PROPERTY PUSHBENCH_CORE_LIBRARIES)
  set(table "set(_pushbench_components abi")
  set(closures "set(_pushbench_component_abi_finds \"\")\n")
  foreach(lib IN LISTS core)
    _pb_component_closure(${lib} components dependencies)
    string(REGEX REPLACE "^pb_" "" component ${lib})
    string(APPEND table " ${component}")
    string(APPEND closures "set(_pushbench_component_${component}_finds \"${dependencies}\")   # needs ${components}\n")
  endforeach()
  set(PUSHBENCH_COMPONENT_TABLE "${table})\n${closures}")

  set(sdk_include ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/../include)
  # Build tree: the headers are the sources' include folders (in the targets).
  set(PUSHBENCH_CONFIG_INCLUDE_DIR ${sdk_include})
  configure_package_config_file(${CMAKE_CURRENT_FUNCTION_LIST_DIR}/pushbenchConfig.cmake.in
    ${PUSHBENCH_BUILD_PACKAGE_DIR}/pushbenchConfig.cmake
    INSTALL_DESTINATION ${PUSHBENCH_CMAKE_INSTALL_DIR}
    INSTALL_PREFIX ${PROJECT_BINARY_DIR}
    PATH_VARS PUSHBENCH_CONFIG_INCLUDE_DIR)
  set(PUSHBENCH_CONFIG_INCLUDE_DIR ${CMAKE_INSTALL_INCLUDEDIR})
  configure_package_config_file(${CMAKE_CURRENT_FUNCTION_LIST_DIR}/pushbenchConfig.cmake.in
    ${PROJECT_BINARY_DIR}/cmake/install/pushbenchConfig.cmake
    INSTALL_DESTINATION ${PUSHBENCH_CMAKE_INSTALL_DIR}
    PATH_VARS PUSHBENCH_CONFIG_INCLUDE_DIR)
  # Not ARCH_INDEPENDENT: the package holds compiled static libraries.
  write_basic_package_version_file(${PUSHBENCH_BUILD_PACKAGE_DIR}/pushbenchConfigVersion.cmake
    VERSION ${PUSHBENCH_PACKAGE_VERSION} COMPATIBILITY SameMajorVersion)
  configure_file(${CMAKE_CURRENT_FUNCTION_LIST_DIR}/PushbenchController.cmake
                 ${PUSHBENCH_BUILD_PACKAGE_DIR}/PushbenchController.cmake COPYONLY)
  install(FILES ${PROJECT_BINARY_DIR}/cmake/install/pushbenchConfig.cmake
                ${PUSHBENCH_BUILD_PACKAGE_DIR}/pushbenchConfigVersion.cmake
                ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/PushbenchController.cmake
          DESTINATION ${PUSHBENCH_CMAKE_INSTALL_DIR} COMPONENT sdk)
endfunction()
