// Faulty controller plugins for the fault-injection suite (test_fault.cpp):
// one source, one fault per compile definition, each misbehaving from
// t >= 0.01 s (tick 10) so that the ticks before it are logged:
//   PB_FAULT_LOOP          step never returns
//   PB_FAULT_SLEEP         step sleeps 60 ms every tick
//   PB_FAULT_LEAK          step allocates and touches 8 MiB per tick, never freed
//   PB_FAULT_EXIT0         step calls exit(0)
//   PB_FAULT_THROW         step throws std::runtime_error
//   PB_FAULT_THROW_CREATE  create throws std::logic_error
//   PB_FAULT_TAU_OVERFLOW  step writes tau[num_joints] and tau[num_joints + 1]
//   PB_FAULT_ALLOC         step allocates (and frees) a std::vector every tick
//   PB_FAULT_STACK         step recurses without end (stack overflow)
// and three that misbehave as soon as the file is loaded (dlopen runs their
// constructor), for `pushbench list`:
//   PB_FAULT_LOAD_SEGV     the constructor dereferences NULL
//   PB_FAULT_LOAD_HANG     the constructor never returns
//   PB_FAULT_LOAD_EXIT     the constructor calls exit(3)
// Written in C++ on purpose: the exceptions must cross the C ABI as a real
// plugin's would, without the SDK glue that catches them.
#include <pushbench/controller_abi.h>

#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <vector>

struct pb_controller {
  uint32_t num_joints = 0;
  double tick = 0;
  std::vector<char*> leaked;
};

namespace {

bool faulty(const pb_state* s) { return s->time >= 0.01 - 1e-12; }

#ifdef PB_FAULT_STACK
// Not a tail call: the frame holds a buffer the call after it reads.
__attribute__((noinline)) double recurse(volatile double depth) {
  volatile char frame[4096];
  frame[0] = static_cast<char>(static_cast<long long>(depth) % 128);  // a double over 127 is no char (UB)
  return recurse(depth + 1) + frame[0];
}
#endif

#if defined(PB_FAULT_LOAD_SEGV) || defined(PB_FAULT_LOAD_HANG) || defined(PB_FAULT_LOAD_EXIT)
__attribute__((constructor)) void onLoad() {
#ifdef PB_FAULT_LOAD_SEGV
  volatile int* p = nullptr;
  *p = 1;
#endif
#ifdef PB_FAULT_LOAD_HANG
  for (volatile unsigned long k = 0;; k = k + 1) {
  }
#endif
#ifdef PB_FAULT_LOAD_EXIT
  std::exit(3);
#endif
}
#endif

pb_controller* create(const pb_create_info* info, char* error, uint32_t cap) {
#ifdef PB_FAULT_THROW_CREATE
  (void)info;
  (void)error;
  (void)cap;
  throw std::logic_error("fault_plugin: create throws on purpose");
#else
  (void)error;
  (void)cap;
  auto* c = new pb_controller;
  c->num_joints = info->robot->num_joints;
  c->leaked.reserve(4096);
  return c;
#endif
}

int32_t reset(pb_controller* c, const pb_state*) {
  c->tick = 0;
  return PB_OK;
}

int32_t step(pb_controller* c, const pb_state* s, pb_command* cmd) {
  for (uint32_t i = 0; i < cmd->num_joints; ++i) cmd->tau[i] = 0.0;
  c->tick += 1;
  if (!faulty(s)) return PB_OK;
#ifdef PB_FAULT_LOOP
  for (volatile unsigned long k = 0;; k = k + 1) {
  }
#endif
#ifdef PB_FAULT_SLEEP
  usleep(60000);
#endif
#ifdef PB_FAULT_LEAK
  char* block = new char[8u << 20];
  std::memset(block, 1, 8u << 20);
  c->leaked.push_back(block);
#endif
#ifdef PB_FAULT_EXIT0
  std::exit(0);
#endif
#ifdef PB_FAULT_THROW
  throw std::runtime_error("fault_plugin: step throws on purpose");
#endif
#ifdef PB_FAULT_TAU_OVERFLOW
  cmd->tau[cmd->num_joints] = 1.0;
  cmd->tau[cmd->num_joints + 1] = 2.0;
#endif
#ifdef PB_FAULT_ALLOC
  std::vector<double> scratch(cmd->num_joints, 0.0);
  cmd->tau[0] = scratch[0];
#endif
#ifdef PB_FAULT_STACK
  cmd->tau[0] = recurse(0) * 0.0;
#endif
  return PB_OK;
}

void destroy(pb_controller* c) {
  for (char* b : c->leaked) delete[] b;
  delete c;
}

const char* last_error(const pb_controller*) { return ""; }

const char* const kNames[] = {"tick"};

int32_t telemetry(const pb_controller* c, pb_telemetry* out) {
  out->count = 1;
  out->names = kNames;
  out->values = &c->tick;
  return PB_OK;
}

const pb_controller_api kApi = {sizeof(pb_controller_api), PB_ABI_MAJOR, PB_ABI_MINOR, PB_FAULT_NAME, "0.0.1",
                                "fault-injection test plugin", create, reset, step, destroy, last_error, telemetry};

}  // namespace

extern "C" PB_EXPORT const pb_controller_api* pushbench_controller_entry(void) { return &kApi; }
