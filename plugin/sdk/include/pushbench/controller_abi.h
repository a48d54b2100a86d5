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
 *     reset(state)  -> once, after create and before the first step, with the
 *                      state at t = 0; never again (the host does not restart
 *                      a controller: every run creates and destroys its own)
 *     step(state, command) -> every control period; must not allocate
 *     telemetry()   -> names are read once after create; values after each step
 *     destroy()     -> once; the plugin frees what it allocated
 *
 * After step() or reset() returns PB_ERROR the host calls last_error() and
 * destroy() only: step() is never called again on that controller.
 *
 * Threading: the host calls the functions of one controller from one thread,
 * never two at once. Different controllers (even of the same plugin) may be
 * driven from different threads, so a plugin keeps no mutable global state.
 *
 * Rules at the boundary
 *   - plain data only: fixed-width integers, doubles, pointers with explicit
 *     lengths; no C++ types, no exceptions may cross (catch them inside);
 *     booleans are int32_t (0 = false, non-zero = true);
 *   - whoever allocates frees: the host owns every pointer it passes in and
 *     the plugin must not keep a pointer into pb_create_info (and what it
 *     points to: robot description, names, URDF and configuration text),
 *     pb_state or pb_command past the call: copy what you need; the plugin
 *     owns its controller object, error text and telemetry buffers, which stay
 *     valid until destroy();
 *   - every struct carries `struct_size` (sizeof as the side that allocates it
 *     compiled it), so a newer reader can tell which fields an older writer
 *     filled in; it is the first field everywhere except in pb_telemetry,
 *     where minor 1 appended it;
 *   - units are SI (m, rad, s, N, N m); quaternions are unit, ordered
 *     (w, x, y, z); "world" is the inertial frame, z up, gravity given below.
 *
 * Versioning: PB_ABI_MAJOR changes on any incompatible change (the host refuses
 * a plugin whose major differs); PB_ABI_MINOR grows when fields are appended at
 * the end of a struct (the host accepts a plugin table at least as large as the
 * minor-0 table and reads only what struct_size covers). pb_abi_compatible()
 * and PB_HAS_FIELD() below are the checks either side makes.
 *
 * Minor 1 appended pb_create_info.host_abi_major/host_abi_minor (the host's
 * header version) and pb_telemetry.struct_size (set by the host). A minor-0
 * plugin ignores both and is accepted unchanged.
 *
 * Minor 2 appended pb_state.num_contact_wrenches/contact_wrench (the measured
 * wrench of each contact frame) and pb_create_info's configuration origins and
 * config_refused flag. A plugin built against minor 0 or 1 reads only the
 * fields before them and runs unchanged; a plugin that needs the wrench
 * refuses an older host in create() (host_abi_minor < 2, see pb_create_info)
 * and checks PB_HAS_FIELD(state, pb_state, contact_wrench).
 *
 * This header compiles as C99 and as C++.
 */
#ifndef PUSHBENCH_CONTROLLER_ABI_H
#define PUSHBENCH_CONTROLLER_ABI_H

#include <stddef.h>
#include <stdint.h>

#define PB_ABI_MAJOR 1
#define PB_ABI_MINOR 2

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

/* 1 if a plugin built against ABI (major, minor) can be driven by code built
 * with this header: same major; any minor (older minors are read through
 * struct_size, newer ones append fields this side does not read). */
static inline int pb_abi_compatible(uint32_t major, uint32_t minor) {
  (void)minor;
  return major == PB_ABI_MAJOR;
}

/* 1 if the struct *p, of type T as written by the other side (p->struct_size
 * bytes), contains FIELD. Read a field appended in a later minor only then. */
#define PB_HAS_FIELD(p, T, FIELD) \
  ((p)->struct_size >= offsetof(T, FIELD) + sizeof(((const T*)0)->FIELD))

/* The robot as the host simulates it. All strings are NUL-terminated. */
typedef struct pb_robot_description {
  uint32_t struct_size;
  const char* urdf_text;   /* the URDF document the world was built from */
  uint64_t urdf_length;    /* bytes in urdf_text, without the NUL */
  const char* urdf_path;   /* absolute path of that file (for resolving and messages) */
  uint32_t num_joints;     /* actuated joints: every revolute and continuous joint of the URDF
                              (fixed joints are not; prismatic and floating ones are refused) */
  const char* const* joint_names; /* [num_joints] URDF joint names in URDF document order;
                                     q, qd, tau use this order */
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
  /* Since minor 1 (check with PB_HAS_FIELD): the ABI the host was built with. */
  uint32_t host_abi_major;
  uint32_t host_abi_minor;
  /* Since minor 2 (check with PB_HAS_FIELD): config_text is composed (a file, its bases, the
   * scenario's `controller:` map, --set), so its lines are not the files'. config_origins[i]
   * is where the dotted key config_origin_keys[i] (list elements by index: "tasks.0.kp") came
   * from, as a message names it: "FILE:LINE: KEY" or "FILE: --set KEY" (KEY as written there).
   * A message about a key names the origin of the key or of the nearest key above it, then
   * the rest of the key and the problem (pb::config::Source::composed does this). */
  uint32_t num_config_origins;
  const char* const* config_origin_keys; /* [num_config_origins] */
  const char* const* config_origins;     /* [num_config_origins] */
  /* Host-owned: create() that fails because of its configuration sets *config_refused = 1
   * (the host then reports bad input, exit 2); NULL if the host does not ask. */
  int32_t* config_refused;
} pb_create_info;

/* Measured robot state handed to reset() and step(). The fields up to qd are
 * all a controller needs; the contact wrenches appended in minor 2 are an
 * optional foot force/torque sensor (a controller may ignore them). */
typedef struct pb_state {
  uint32_t struct_size;
  uint32_t num_joints;          /* = robot->num_joints */
  double time;                  /* [s] simulation time of this sample */
  double base_position[3];      /* [m] base-link frame origin in world */
  double base_orientation[4];   /* base-link orientation in world, unit quaternion (w, x, y, z) */
  double base_linear_velocity[3];  /* [m/s] velocity of the base-link origin, world frame */
  double base_angular_velocity[3]; /* [rad/s] base-link angular velocity, world frame */
  const double* q;              /* [num_joints] joint positions [rad]; continuous joints are
                                   not wrapped (they count turns, as the simulator integrates) */
  const double* qd;             /* [num_joints] joint velocities [rad/s] */
  /* Since minor 2 (check with PB_HAS_FIELD(state, pb_state, contact_wrench)):
   * the measured wrench of each contact frame, a force/torque sensor at the
   * frame. Entry i belongs to robot->contact_frames[i]: the wrench the
   * environment exerts on the body carrying that frame (the sum over all its
   * contact points), as [fx, fy, fz, tx, ty, tz]: force [N] and torque [N m]
   * about the frame's origin, both in the frame's axes (for a sole frame with
   * z along the sole normal, fz > 0 is the load on the foot). It is the
   * wrench of the last physics substep before `time` (zero at t = 0, before
   * the first step, and while the body touches nothing), with the sensor noise
   * and delay of the scenario. Two frames on one body both report that
   * body's whole wrench, each about its own origin. */
  uint32_t num_contact_wrenches; /* robot->num_contacts when measured, 0 when not */
  const double* contact_wrench;  /* [6 * num_contact_wrenches], NULL when 0 */
} pb_state;

/* Output of step(): the plugin writes tau[0 .. num_joints-1]. The host rejects
 * non-finite values (the run ends as failed) and clamps to the URDF effort
 * limits, counting each clamp in the log. The torque held over the whole
 * control period [t, t + control_period) that follows the state's time t.
 * Sign: positive tau accelerates the joint in the positive direction of its
 * URDF axis (tau acts on the child link, its reaction on the parent). */
typedef struct pb_command {
  uint32_t struct_size;
  uint32_t num_joints;
  double* tau;                  /* [num_joints] joint torques [N m], host-owned buffer */
} pb_command;

/* Named scalar channels the plugin publishes. `names` and `values` point into
 * plugin-owned memory that stays valid until destroy(); `count` and `names` do
 * not change after create(); `values` is refreshed by every step(). The names
 * the host gives a meaning to are in pushbench/telemetry_names.h. */
typedef struct pb_telemetry {
  uint32_t count;
  const char* const* names;     /* [count] channel names, e.g. "qp.status", "gain.kp.lKnee" */
  const double* values;         /* [count] values of the last step */
  /* Since minor 1: sizeof(pb_telemetry) as the HOST compiled it, set before
   * telemetry() is called; the plugin writes only fields it covers. A plugin
   * reads it only when pb_create_info says the host is minor >= 1. */
  uint32_t struct_size;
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
  /* Start from this state (t = 0; called once, see the life cycle above). */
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
