/* joint_hold_c -- the plain-C example plugin: the pb_controller_api table of
 * <pushbench/controller_abi.h> written by hand, without the C++ glue.
 *
 *   tau_i = kp * (q0_i - q_i) - kd * qd_i
 *
 * holds every joint at the position it had at reset(), with one stiffness and
 * one damping for all joints (no gravity feed-forward; joint_pd is the C++
 * reference with per-joint gains and targets). What the ABI asks of every
 * plugin, as this file does it (docs/abi.md):
 *   - allocate in create() only; step() writes into the host's buffers;
 *   - copy what is needed from pb_create_info and pb_state, keep no pointer;
 *   - no mutable global state: two controllers of one plugin share nothing;
 *   - reject unknown configuration keys, with one-line errors "PLACE: PROBLEM",
 *     PLACE where the key came from as the host recorded it (config_origins:
 *     "FILE:LINE: KEY" or "FILE: --set KEY"), else "CONFIG_PATH: KEY" (or
 *     "joint_hold_c config: KEY" without a file), and say so through
 *     config_refused (the host then exits 2).
 *
 * Configuration (YAML, top-level scalars only; the host hands over the composed text):
 *   kp: 100    # [N m/rad] >= 0
 *   kd: 5      # [N m s/rad] >= 0
 * An empty configuration (or {}) keeps these defaults.
 *
 * Telemetry: hold.err_max, the largest |q0_i - q_i| of the last step [rad]. */
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <pushbench/controller_abi.h>

struct pb_controller {
  uint32_t num_joints;
  double kp, kd;
  double* q0;            /* [num_joints] the hold targets, set by reset() */
  int has_target;        /* reset() has run */
  double err_max;        /* the telemetry value */
  char error[256];       /* last_error() */
};

static const char* const kTelemetryNames[] = {"hold.err_max"};

static void formatError(char* out, uint32_t capacity, const char* fmt, ...) {
  va_list args;
  if (!out || capacity == 0) return;
  va_start(args, fmt);
  vsnprintf(out, capacity, fmt, args);
  va_end(args);
}

/* Trims spaces and tabs at both ends of [*begin, *end). */
static void trim(const char** begin, const char** end) {
  while (*begin < *end && (**begin == ' ' || **begin == '\t')) ++*begin;
  while (*end > *begin && ((*end)[-1] == ' ' || (*end)[-1] == '\t' || (*end)[-1] == '\r')) --*end;
}

/* Where the configuration key `key` came from: the host's origin of it (minor 2), else "PATH: KEY". */
static void placeOf(const pb_create_info* info, const char* path, const char* key, char* out, size_t capacity) {
  uint32_t i;
  if (PB_HAS_FIELD(info, pb_create_info, config_origins) && info->config_origin_keys && info->config_origins)
    for (i = 0; i < info->num_config_origins; ++i)
      if (info->config_origin_keys[i] && info->config_origins[i] && strcmp(info->config_origin_keys[i], key) == 0) {
        snprintf(out, capacity, "%s", info->config_origins[i]);
        return;
      }
  snprintf(out, capacity, "%s: %s", path, key);
}

/* One "key: value" line (trimmed, comment removed) into kp / kd. Returns 0 on
 * success, else writes the one-line error. `seen` marks keys already given. */
static int parseLine(const pb_create_info* info, const char* begin, const char* end, int nested, const char* path,
                     double* kp, double* kd, int seen[2], char* error, uint32_t capacity) {
  const char* colon = memchr(begin, ':', (size_t)(end - begin));
  const char* key_end = colon ? colon : end;
  const char* value = colon ? colon + 1 : end;
  char key[64], number[64], place[512], *stop;
  double v;
  int which;
  if (nested) {
    formatError(error, capacity, "%s: a nested value: joint_hold_c takes only top-level kp and kd", path);
    return -1;
  }
  trim(&begin, &key_end);
  snprintf(key, sizeof key, "%.*s", (int)(key_end - begin), begin);
  placeOf(info, path, key, place, sizeof place);
  if (strcmp(key, "kp") == 0) {
    which = 0;
  } else if (strcmp(key, "kd") == 0) {
    which = 1;
  } else {
    formatError(error, capacity, "%s: unknown key (allowed: kd, kp)", place);
    return -1;
  }
  if (seen[which]++) {
    formatError(error, capacity, "%s: given twice", place);
    return -1;
  }
  trim(&value, &end);
  if (value == end || (size_t)(end - value) >= sizeof number) {
    formatError(error, capacity, "%s: must be a number", place);
    return -1;
  }
  snprintf(number, sizeof number, "%.*s", (int)(end - value), value);
  errno = 0;
  v = strtod(number, &stop);
  if (*stop != '\0' || errno != 0 || !isfinite(v)) {
    formatError(error, capacity, "%s: must be a number", place);
    return -1;
  }
  if (v < 0) {
    formatError(error, capacity, "%s: must be >= 0", place);
    return -1;
  }
  *(which == 0 ? kp : kd) = v;
  return 0;
}

/* 1 if [b, e) is the text s. */
static int isText(const char* b, const char* e, const char* s) {
  return (size_t)(e - b) == strlen(s) && strncmp(b, s, (size_t)(e - b)) == 0;
}

/* The configuration text, line by line: comments, blank lines, "---" and an empty "{}" skipped. */
static int parseConfig(const pb_create_info* info, double* kp, double* kd, char* error, uint32_t capacity) {
  const char* path = info->config_path && info->config_path[0] ? info->config_path : "joint_hold_c config";
  const char* text = info->config_text ? info->config_text : "";
  const char* end = text + (info->config_text ? info->config_length : 0);
  int seen[2] = {0, 0};
  while (text < end) {
    const char* line_end = memchr(text, '\n', (size_t)(end - text));
    const char* comment;
    const char *b = text, *e;
    int nested;
    if (!line_end) line_end = end;
    comment = memchr(text, '#', (size_t)(line_end - text));
    e = comment ? comment : line_end;
    nested = b < e && (*b == ' ' || *b == '\t');
    trim(&b, &e);
    if (b != e && !isText(b, e, "{}") && !isText(b, e, "---") &&
        parseLine(info, b, e, nested, path, kp, kd, seen, error, capacity) != 0)
      return -1;
    text = line_end + 1;
  }
  return 0;
}

static pb_controller* holdCreate(const pb_create_info* info, char* error, uint32_t capacity) {
  pb_controller* c;
  double kp = 100.0, kd = 5.0;
  if (!info || !info->robot) {
    formatError(error, capacity, "joint_hold_c: create: null create info");
    return NULL;
  }
  if (parseConfig(info, &kp, &kd, error, capacity) != 0) {
    if (PB_HAS_FIELD(info, pb_create_info, config_refused) && info->config_refused) *info->config_refused = 1;
    return NULL;
  }
  c = (pb_controller*)calloc(1, sizeof *c);
  if (!c) {
    formatError(error, capacity, "joint_hold_c: create: out of memory");
    return NULL;
  }
  c->num_joints = info->robot->num_joints;
  c->kp = kp;
  c->kd = kd;
  c->q0 = (double*)calloc(c->num_joints ? c->num_joints : 1, sizeof(double));
  if (!c->q0) {
    free(c);
    formatError(error, capacity, "joint_hold_c: create: out of memory");
    return NULL;
  }
  return c;
}

static int checkState(pb_controller* c, const pb_state* s, const char* call) {
  if (!s || !s->q || !s->qd || s->num_joints != c->num_joints) {
    formatError(c->error, sizeof c->error, "joint_hold_c: %s: expected a state of %u joints", call,
                (unsigned)c->num_joints);
    return -1;
  }
  return 0;
}

static int32_t holdReset(pb_controller* c, const pb_state* s) {
  uint32_t i;
  if (checkState(c, s, "reset") != 0) return PB_ERROR;
  for (i = 0; i < c->num_joints; ++i) c->q0[i] = s->q[i];
  c->has_target = 1;
  c->err_max = 0.0;
  return PB_OK;
}

static int32_t holdStep(pb_controller* c, const pb_state* s, pb_command* cmd) {
  uint32_t i;
  double err_max = 0.0;
  if (checkState(c, s, "step") != 0) return PB_ERROR;
  if (!cmd || !cmd->tau || cmd->num_joints != c->num_joints) {
    formatError(c->error, sizeof c->error, "joint_hold_c: step: expected a command of %u joints", (unsigned)c->num_joints);
    return PB_ERROR;
  }
  if (!c->has_target) {
    formatError(c->error, sizeof c->error, "joint_hold_c: step: called before reset");
    return PB_ERROR;
  }
  for (i = 0; i < c->num_joints; ++i) {
    const double e = c->q0[i] - s->q[i];
    cmd->tau[i] = c->kp * e - c->kd * s->qd[i];
    if (fabs(e) > err_max) err_max = fabs(e);
  }
  c->err_max = err_max;
  return PB_OK;
}

static void holdDestroy(pb_controller* c) {
  if (!c) return;
  free(c->q0);
  free(c);
}

static const char* holdLastError(const pb_controller* c) { return c ? c->error : ""; }

static int32_t holdTelemetry(const pb_controller* c, pb_telemetry* out) {
  out->count = 1;
  out->names = kTelemetryNames;
  out->values = &c->err_max;
  return PB_OK;
}

static const pb_controller_api kApi = {
    sizeof(pb_controller_api), PB_ABI_MAJOR, PB_ABI_MINOR, "joint_hold_c", "1.0.0",
    "holds every joint at its reset position, one kp and kd (plain-C example)",
    holdCreate, holdReset, holdStep, holdDestroy, holdLastError, holdTelemetry};

PB_EXPORT const pb_controller_api* pushbench_controller_entry(void) { return &kApi; }
