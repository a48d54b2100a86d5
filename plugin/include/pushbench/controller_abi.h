/*
 * pushbench controller ABI — the one header a controller plugin author reads.
 *
 * A controller is a shared object that exports exactly one symbol,
 * `pushbench_controller_entry` (PB_ENTRY_SYMBOL), returning a pointer to a
 * constant `pb_controller_api` table. The host (`pushbench run`) dlopen()s the
 * file, checks the table's ABI major version and size, then drives the
 * controller:
 *
 *     create(info)  -> once, before the run; the plugin may allocate here
 *     reset(state)  -> once at t = 0 (and again if the host restarts a run)
 *     step(state, command) -> every control period; must not allocate
 *     telemetry()   -> names are read once after create; values after each step
 *     destroy()     -> once; the plugin frees what it allocated
 *
 * Rules at the boundary
 *   - plain data only: fixed-width integers, doubles, pointers with explicit
 *     lengths; no C++ types, no exceptions may cross (catch them inside);
 *     booleans are int32_t (0 = false, non-zero = true);
 *   - whoever allocates frees: the host owns every pointer it passes in and
 *     the plugin must not keep a pointer into pb_state or pb_command past the
 *     call; the plugin owns its controller object, error text and telemetry
 *     buffers, which stay valid until destroy();
 *   - every struct starts with `struct_size` (sizeof as the writer compiled it),
 *     so a newer reader can tell which fields an older writer filled in;
 *   - units are SI (m, rad, s, N, N m); quaternions are unit, ordered
 *     (w, x, y, z); "world" is the inertial frame, z up, gravity given below.
 *
 * Versioning: PB_ABI_MAJOR changes on any incompatible change (the host refuses
 * a plugin whose major differs); PB_ABI_MINOR grows when fields are appended at
 * the end of a struct (the host accepts a plugin table at least as large as the
 * minor-0 table and reads only what struct_size covers).
 *
 * This header compiles as C99 and as C++.
 */
#ifndef PUSHBENCH_CONTROLLER_ABI_H
#define PUSHBENCH_CONTROLLER_ABI_H

#include <stdint.h>

#define PB_ABI_MAJOR 1
#define PB_ABI_MINOR 0

/* The one exported symbol, as a string for dlsym(). */
#define PB_ENTRY_SYMBOL "pushbench_controller_entry"

#if defined(_WIN32)
#define PB_EXPORT __declspec(dllexport)
#else
#define PB_EXPORT __attribute__((visibility("default")))
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* Return codes of reset() and step(). */
#define PB_OK 0
#define PB_ERROR 1 /* the controller cannot go on; last_error() says why */

/* Opaque controller instance, allocated by the plugin in create(). */
typedef struct pb_controller pb_controller;

/* The robot as the host simulates it. All strings are NUL-terminated. */
typedef struct pb_robot_description {
  uint32_t struct_size;
  const char* urdf_text;   /* the URDF document the world was built from */
  uint64_t urdf_length;    /* bytes in urdf_text, without the NUL */
  const char* urdf_path;   /* absolute path of that file (for resolving and messages) */
  uint32_t num_joints;     /* actuated joints, in the host's order */
  const char* const* joint_names; /* [num_joints] URDF joint names; q, qd, tau use this order */
  uint32_t num_contacts;   /* contact frames the scenario declares */
  const char* const* contact_frames; /* [num_contacts] URDF link names (e.g. feet) */
  double gravity[3];       /* world-frame gravity acceleration [m/s^2], e.g. (0, 0, -9.81) */
} pb_robot_description;

/* Everything create() gets. */
typedef struct pb_create_info {
  uint32_t struct_size;
  const pb_robot_description* robot;
  double control_period;   /* [s] time between step() calls, e.g. 0.001 */
  const char* config_text; /* controller configuration (YAML), scenario overrides merged in */
  uint64_t config_length;  /* bytes in config_text, without the NUL */
  const char* config_path; /* file the configuration came from ("" if none), for messages
                              and for resolving relative paths inside it */
} pb_create_info;

/* Measured robot state handed to reset() and step(). No contact forces: the
 * controller must work without force sensors. */
typedef struct pb_state {
  uint32_t struct_size;
  uint32_t num_joints;          /* = robot->num_joints */
  double time;                  /* [s] simulation time of this sample */
  double base_position[3];      /* [m] base-link frame origin in world */
  double base_orientation[4];   /* base-link orientation in world, unit quaternion (w, x, y, z) */
  double base_linear_velocity[3];  /* [m/s] velocity of the base-link origin, world frame */
  double base_angular_velocity[3]; /* [rad/s] base-link angular velocity, world frame */
  const double* q;              /* [num_joints] joint positions [rad] */
  const double* qd;             /* [num_joints] joint velocities [rad/s] */
} pb_state;

/* Output of step(): the plugin writes tau[0 .. num_joints-1]. The host rejects
 * non-finite values (the run ends as failed) and clamps to the URDF effort
 * limits, counting each clamp in the log. */
typedef struct pb_command {
  uint32_t struct_size;
  uint32_t num_joints;
  double* tau;                  /* [num_joints] joint torques [N m], host-owned buffer */
} pb_command;

/* Named scalar channels the plugin publishes. `names` and `values` point into
 * plugin-owned memory that stays valid until destroy(); `count` and `names` do
 * not change after create(); `values` is refreshed by every step(). */
typedef struct pb_telemetry {
  uint32_t count;
  const char* const* names;     /* [count] channel names, e.g. "qp.status", "gain.kp.lKnee" */
  const double* values;         /* [count] values of the last step */
} pb_telemetry;

/* The table the entry symbol returns. Fields are only ever appended. */
typedef struct pb_controller_api {
  uint32_t struct_size;         /* sizeof(pb_controller_api) as the plugin compiled it */
  uint32_t abi_major;           /* PB_ABI_MAJOR the plugin was built against */
  uint32_t abi_minor;           /* PB_ABI_MINOR the plugin was built against */
  const char* name;             /* short identifier, e.g. "wblc_fixed" */
  const char* version;          /* plugin version, e.g. "1.0.0" */
  const char* description;      /* one line for `--help` listings */

  /* Build a controller. On failure return NULL and write a one-line message
   * (NUL-terminated, truncated to error_capacity) into `error`. */
  pb_controller* (*create)(const pb_create_info* info, char* error, uint32_t error_capacity);
  /* Start (or restart) from this state. */
  int32_t (*reset)(pb_controller* controller, const pb_state* state);
  /* One control tick. Must not allocate. */
  int32_t (*step)(pb_controller* controller, const pb_state* state, pb_command* command);
  /* Free everything create() allocated. NULL is allowed and ignored. */
  void (*destroy)(pb_controller* controller);
  /* The reason for the last PB_ERROR ("" if none); plugin-owned, valid until the next call. */
  const char* (*last_error)(const pb_controller* controller);
  /* Describe the telemetry channels; returns PB_OK. */
  int32_t (*telemetry)(const pb_controller* controller, pb_telemetry* out);
} pb_controller_api;

/* Signature of the entry symbol. */
typedef const pb_controller_api* (*pb_entry_fn)(void);

/* Plugins define this (and export nothing else). */
PB_EXPORT const pb_controller_api* pushbench_controller_entry(void);

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* PUSHBENCH_CONTROLLER_ABI_H */
