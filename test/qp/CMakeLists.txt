# test_qp: pb_qp against known solutions, NLopt SLSQP and the KKT conditions.
pb_add_test(test_qp SOURCES test_qp.cpp test_qp_alloc.cpp test_qp_io.cpp LIBS pb_test_alloc_counter pb_qp EXPORTS
            DEFINES PB_QP_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data" DISCOVERY_TIMEOUT 30)
