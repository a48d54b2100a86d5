# pb_locomotion: the walking reference generator of the paper's Section 4.3
# (footstep plan, DCM planner of eqs. 37-38, swing feet, contact transitions of
# eq. 39 and their state machine). Pure maths on Eigen; the WBLC tasks consume
# its per-tick output (docs/locomotion.md).
pb_add_core_library(pb_locomotion
  src/config.cpp
  src/orientation.cpp
  src/footstep_plan.cpp
  src/dcm_planner.cpp
  src/com_from_dcm.cpp
  src/swing_trajectory.cpp
  src/contact_transition.cpp
  src/walking_generator.cpp
  src/telemetry.cpp)
target_link_libraries(pb_locomotion PUBLIC Eigen3::Eigen pushbench_abi PRIVATE yaml-cpp)  # pushbench_abi: sdk/config_error.hpp in config.hpp

# The LIP push bound (docs/locomotion.md, "The LIP bound"): a linear program
# solved with GLPK, in its own library so that the controllers do not link GLPK.
pb_add_core_library(pb_lip_bound
  src/lip_bound.cpp
  src/walking_support.cpp)
target_link_libraries(pb_lip_bound PUBLIC pb_locomotion Eigen3::Eigen PRIVATE GLPK::GLPK)

# Prints the plan of a `walking:` configuration (docs/locomotion.md, "Example").
add_executable(pb_walking_plan tools/walking_plan.cpp)
target_link_libraries(pb_walking_plan PRIVATE pb_locomotion)
