// pushbench locomotion: the walking reference generator of the paper's
// Section 4.3 (docs/locomotion.md). One concept per header:
//   config.hpp              `walking:` section (config.cpp)
//   footstep_plan.hpp       footsteps in the mid-feet yaw frame (footstep_plan.cpp)
//   dcm_planner.hpp         DCM plan, eqs. (37)-(38) (dcm_planner.cpp, com_from_dcm.cpp)
//   hermite.hpp             cubic Hermite segment in real time
//   orientation.hpp         quaternion curve with zero end rates (orientation.cpp)
//   swing_trajectory.hpp    swing foot (swing_trajectory.cpp)
//   contact_transition.hpp  force-cap ramps and eq. (39) (contact_transition.cpp)
//   walking_generator.hpp   state machine and per-tick output (walking_generator.cpp)
//   telemetry.hpp           walking telemetry channels (telemetry.cpp)
#pragma once

#include <pushbench/locomotion/config.hpp>
#include <pushbench/locomotion/contact_transition.hpp>
#include <pushbench/locomotion/dcm_planner.hpp>
#include <pushbench/locomotion/footstep_plan.hpp>
#include <pushbench/locomotion/hermite.hpp>
#include <pushbench/locomotion/orientation.hpp>
#include <pushbench/locomotion/swing_trajectory.hpp>
#include <pushbench/locomotion/walking_generator.hpp>
#include <pushbench/locomotion/telemetry.hpp>
