# pb_qp: dense convex QP solvers (Goldfarb-Idnani, NLopt SLSQP). docs/qp.md
pb_add_core_library(pb_qp
  src/goldfarb_idnani.cpp
  src/nlopt_slsqp.cpp
  src/problem.cpp
  src/problem_io.cpp)
target_link_libraries(pb_qp PUBLIC Eigen3::Eigen PRIVATE NLopt::nlopt)
