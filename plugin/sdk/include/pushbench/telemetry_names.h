/*
 * Telemetry channel names the host reads (docs/abi.md "Reserved telemetry").
 *
 * A plugin may publish any channel; these names have a meaning to the host:
 * they feed the metrics and the compare plots. A plugin that publishes one of
 * them must give it this meaning and unit. Every other channel is only logged
 * (as `tm.<name>` in log.csv).
 *
 * This header compiles as C99 and as C++.
 */
#ifndef PUSHBENCH_TELEMETRY_NAMES_H
#define PUSHBENCH_TELEMETRY_NAMES_H

/* [m] the CoM position the controller tracks this tick, world frame. When all
 * three are published, the metrics measure the CoM error against it; without
 * them, against the CoM at the start of the metrics window. */
#define PB_TM_COM_DES_X "com.des.x"
#define PB_TM_COM_DES_Y "com.des.y"
#define PB_TM_COM_DES_Z "com.des.z"

/* [N] the controller's estimate of the external force on the robot, world
 * frame; compared with the force the scenario applied. */
#define PB_TM_EST_FORCE_X "est.force.x"
#define PB_TM_EST_FORCE_Y "est.force.y"
#define PB_TM_EST_FORCE_Z "est.force.z"

/* Prefix of the gains in use (e.g. "gain.kp_h.lKnee"); `pushbench compare`
 * plots the first ten such channels of each controller. */
#define PB_TM_GAIN_PREFIX "gain."

/* Walking (docs/cli.md "walking"): the host measures the walk against the plan
 * the controller publishes here, with the true feet and CoM of the world.
 * [-] contact state machine phase, one of the PB_WALK_PHASE_* ids. */
#define PB_TM_WALK_PHASE "walk.phase"
#define PB_WALK_PHASE_INITIAL_STAND 0
#define PB_WALK_PHASE_TRANSFER 1
#define PB_WALK_PHASE_LIFT_OFF 2
#define PB_WALK_PHASE_SWING 3
#define PB_WALK_PHASE_FINAL_STAND 4
/* [-] index of the current or next swing (0-based; -1 before the walk); the
 * number of swings once every swing has ended. */
#define PB_TM_WALK_STEP "walk.step"
/* Per contact frame F of pb_robot_description.contact_frames that walks:
 * "walk.contact.F" [-] 1 while the plan has F in stance (also while its load
 * ramps down before lift-off), 0 while it swings; and
 * "walk.target.F.x", ".y", ".z" [m] the planned footstep (contact-frame
 * position, world) of F's current swing; in stance, that of its last swing
 * (the plan, not where it landed), or its start position before its first. */
#define PB_TM_WALK_CONTACT_PREFIX "walk.contact."
#define PB_TM_WALK_TARGET_PREFIX "walk.target."

#endif /* PUSHBENCH_TELEMETRY_NAMES_H */
