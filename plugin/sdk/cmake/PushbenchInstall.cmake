# Install rules of the SDK (component "sdk"): the SDK headers, the package
# config (+ version file), the exported pushbench::abi target and the
# pushbench_add_controller() helper. The host binary and the plugins install
# with their own targets (components "host" and "plugins").
include_guard(GLOBAL)
include(CMakePackageConfigHelpers)

# The ABI major, read from the header so there is one source of truth.
file(STRINGS ${CMAKE_CURRENT_LIST_DIR}/../include/pushbench/controller_abi.h _pb_major
     REGEX "^#define PB_ABI_MAJOR [0-9]+")
string(REGEX REPLACE ".* ([0-9]+)$" "\\1" PUSHBENCH_ABI_MAJOR "${_pb_major}")

set(PUSHBENCH_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/pushbench)
set_target_properties(pushbench_abi PROPERTIES EXPORT_NAME abi)
install(TARGETS pushbench_abi EXPORT pushbenchTargets COMPONENT sdk)
install(DIRECTORY ${CMAKE_CURRENT_LIST_DIR}/../include/pushbench
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT sdk)
install(EXPORT pushbenchTargets NAMESPACE pushbench:: DESTINATION ${PUSHBENCH_CMAKE_INSTALL_DIR} COMPONENT sdk)
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/pushbenchConfig.cmake.in
  ${PROJECT_BINARY_DIR}/cmake/pushbenchConfig.cmake
  INSTALL_DESTINATION ${PUSHBENCH_CMAKE_INSTALL_DIR}
  PATH_VARS CMAKE_INSTALL_INCLUDEDIR)
# The ABI, not the project version, decides compatibility; the project version
# moves with it only at a major bump, so SameMajorVersion is the right rule.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cmake/pushbenchConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cmake/pushbenchConfig.cmake
              ${PROJECT_BINARY_DIR}/cmake/pushbenchConfigVersion.cmake
              ${CMAKE_CURRENT_LIST_DIR}/PushbenchController.cmake
        DESTINATION ${PUSHBENCH_CMAKE_INSTALL_DIR} COMPONENT sdk)
