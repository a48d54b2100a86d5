# test_qp: pb_qp against known solutions, NLopt SLSQP and the KKT conditions.
add_executable(test_qp test_qp.cpp test_qp_alloc.cpp test_qp_io.cpp)
target_link_libraries(test_qp PRIVATE pb_test_alloc_counter pb_qp GTest::gtest_main)
set_target_properties(test_qp PROPERTIES ENABLE_EXPORTS ON)
target_compile_definitions(test_qp PRIVATE PB_QP_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(test_qp DISCOVERY_TIMEOUT 30)
