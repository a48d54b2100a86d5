# bench_qp: QP backends on WBLC-sized problems (docs/qp.md has the numbers).
add_executable(bench_qp bench_qp.cpp)
target_include_directories(bench_qp PRIVATE ${PROJECT_SOURCE_DIR}/test/qp)  # random_qp.hpp
target_link_libraries(bench_qp PRIVATE pb_qp benchmark::benchmark)
target_compile_definitions(bench_qp PRIVATE PB_QP_DATA_DIR="${PROJECT_SOURCE_DIR}/test/qp/data")
