# pb_qp: dense convex QP solvers (Goldfarb-Idnani, NLopt SLSQP). docs/qp.md
add_library(pb_qp STATIC
  src/goldfarb_idnani.cpp
  src/nlopt_slsqp.cpp
  src/problem.cpp
  src/problem_io.cpp)
target_include_directories(pb_qp PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(pb_qp PUBLIC Eigen3::Eigen PRIVATE NLopt::nlopt)
set_target_properties(pb_qp PROPERTIES POSITION_INDEPENDENT_CODE ON)
