/* Purpose-built plugins for the ABI and run-loop tests. One source, one
 * behaviour per compile definition (see test/abi/CMakeLists.txt):
 *   PB_TEST_GOOD          a correct plugin: tau = 0, telemetry "tick"
 *   PB_TEST_WRONG_MAJOR   abi_major = PB_ABI_MAJOR + 1
 *   PB_TEST_SHORT_TABLE   struct_size = 24
 *   PB_TEST_NULL_FN       step = NULL
 *   PB_TEST_EMPTY_NAME    name = ""
 *   PB_TEST_NULL_TABLE    the entry returns NULL
 *   PB_TEST_CREATE_FAILS  create returns NULL with a message
 *   PB_TEST_NAN           step writes NaN on joint 1 from t >= 0.01 s
 *   PB_TEST_STEP_ERROR    step returns PB_ERROR from t >= 0.01 s
 *   PB_TEST_SEGFAULT      step dereferences NULL from t >= 0.02 s
 *   PB_TEST_HANG          step never returns from t >= 0.01 s (a timeout must stop it)
 *   PB_TEST_MINOR0        declares abi_minor 0 and touches no field minor 1 appended
 *                         (what a plugin built against the minor-0 header does)
 *   PB_TEST_MINOR1        create fails unless pb_create_info says the host speaks
 *                         this ABI (host_abi_major/minor, checked with PB_HAS_FIELD);
 *                         telemetry fails unless the host set pb_telemetry.struct_size
 *   PB_TEST_V1_1          built against the frozen 1.1 header (plugins/abi_1_1): a plugin
 *                         compiled before minor 2 appended the contact wrenches; step
 *                         writes tau[i] = q[i] + time, reading only the 1.1 layout
 *   PB_TEST_MINOR2        needs the contact wrenches of minor 2: create fails unless the
 *                         host announces minor >= 2, step fails unless the state carries
 *                         one per contact frame; telemetry echoes the wrench of contact
 *                         frame 0 as it was handed to step (w0.fx .. w0.tz)
 * Written in C99 on purpose: the ABI header must serve C plugins too. */
#include <pushbench/controller_abi.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

/* Some variants leave a function out of the table; keep -Wunused quiet. */
#define PB_TEST_FN static __attribute__((unused))

struct pb_controller {
  uint32_t num_joints;
  uint32_t num_contacts;
  double tick;
  double w0[6]; /* PB_TEST_MINOR2: contact frame 0's wrench of the last step; follows tick in telemetry */
};

PB_TEST_FN pb_controller* create(const pb_create_info* info, char* error, uint32_t cap) {
#ifdef PB_TEST_CREATE_FAILS
  (void)info;
  snprintf(error, cap, "test_plugin: refusing to start on purpose");
  return NULL;
#else
  pb_controller* c;
#ifdef PB_TEST_MINOR1
  if (!PB_HAS_FIELD(info, pb_create_info, host_abi_minor) ||
      !pb_abi_compatible(info->host_abi_major, info->host_abi_minor) || info->host_abi_minor < 1) {
    snprintf(error, cap, "test_plugin: the host does not announce ABI %d.%d", PB_ABI_MAJOR, PB_ABI_MINOR);
    return NULL;
  }
#endif
#ifdef PB_TEST_MINOR2
  if (!PB_HAS_FIELD(info, pb_create_info, host_abi_minor) || info->host_abi_major != PB_ABI_MAJOR ||
      info->host_abi_minor < 2) {
    snprintf(error, cap, "test_plugin: needs the contact wrenches of ABI %d.2; the host speaks %u.%u", PB_ABI_MAJOR,
             PB_HAS_FIELD(info, pb_create_info, host_abi_minor) ? (unsigned)info->host_abi_major : 1u,
             PB_HAS_FIELD(info, pb_create_info, host_abi_minor) ? (unsigned)info->host_abi_minor : 0u);
    return NULL;
  }
#endif
  c = (pb_controller*)calloc(1, sizeof(pb_controller));
  (void)error;
  (void)cap;
  c->num_joints = info->robot->num_joints;
  c->num_contacts = info->robot->num_contacts;
  return c;
#endif
}

PB_TEST_FN int32_t reset(pb_controller* c, const pb_state* s) {
  (void)s;
  c->tick = 0;
  return PB_OK;
}

PB_TEST_FN int32_t step(pb_controller* c, const pb_state* s, pb_command* cmd) {
  uint32_t i;
  for (i = 0; i < cmd->num_joints; ++i) cmd->tau[i] = 0.0;
  c->tick += 1;
  (void)s;
#ifdef PB_TEST_V1_1
  for (i = 0; i < cmd->num_joints && i < s->num_joints; ++i) cmd->tau[i] = s->q[i] + s->time;
#endif
#ifdef PB_TEST_MINOR2
  if (!PB_HAS_FIELD(s, pb_state, contact_wrench) || s->num_contact_wrenches != c->num_contacts ||
      (c->num_contacts > 0 && s->contact_wrench == NULL))
    return PB_ERROR;
  if (s->num_contact_wrenches > 0)
    for (i = 0; i < 6; ++i) c->w0[i] = s->contact_wrench[i];
#endif
#ifdef PB_TEST_NAN
  if (s->time >= 0.01 - 1e-12 && cmd->num_joints > 1) cmd->tau[1] = NAN;
#endif
#ifdef PB_TEST_STEP_ERROR
  if (s->time >= 0.01 - 1e-12) return PB_ERROR;
#endif
#ifdef PB_TEST_SEGFAULT
  if (s->time >= 0.02 - 1e-12) {
    volatile double* p = NULL;
    *p = 1.0; /* a real SIGSEGV */
  }
#endif
#ifdef PB_TEST_HANG
  if (s->time >= 0.01 - 1e-12) {
    volatile unsigned long spin = 0;
    for (;;) ++spin;
  }
#endif
  return PB_OK;
}

PB_TEST_FN void destroy(pb_controller* c) { free(c); }

PB_TEST_FN const char* last_error(const pb_controller* c) {
  (void)c;
#ifdef PB_TEST_STEP_ERROR
  return "test_plugin: step failed on purpose";
#elif defined(PB_TEST_MINOR2)
  return "test_plugin: the state carries no contact wrench per contact frame";
#else
  return "";
#endif
}

#ifdef PB_TEST_MINOR2
static const char* const kNames[] = {"tick", "w0.fx", "w0.fy", "w0.fz", "w0.tx", "w0.ty", "w0.tz"};
#else
static const char* const kNames[] = {"tick"};
#endif

PB_TEST_FN int32_t telemetry(const pb_controller* c, pb_telemetry* out) {
#ifdef PB_TEST_MINOR1
  if (out->struct_size != sizeof(pb_telemetry)) return PB_ERROR;
#endif
  out->count = (uint32_t)(sizeof(kNames) / sizeof(kNames[0]));
  out->names = kNames;
  out->values = &c->tick;
  return PB_OK;
}

static const pb_controller_api kApi __attribute__((unused)) = {
#ifdef PB_TEST_SHORT_TABLE
    24,
#else
    sizeof(pb_controller_api),
#endif
#ifdef PB_TEST_WRONG_MAJOR
    PB_ABI_MAJOR + 1,
#else
    PB_ABI_MAJOR,
#endif
#ifdef PB_TEST_MINOR0
    0,
#else
    PB_ABI_MINOR,
#endif
#ifdef PB_TEST_EMPTY_NAME
    "",
#else
    PB_TEST_NAME,
#endif
    "0.0.1",
    "purpose-built test plugin",
    create,
    reset,
#ifdef PB_TEST_NULL_FN
    NULL,
#else
    step,
#endif
    destroy,
    last_error,
    telemetry};

PB_EXPORT const pb_controller_api* pushbench_controller_entry(void) {
#ifdef PB_TEST_NULL_TABLE
  return NULL;
#else
  return &kApi;
#endif
}
