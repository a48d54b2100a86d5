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
//   PB_FAULT_FORGE_STATE   step casts away const and overwrites its input: time, q, base z
//   PB_FAULT_CHDIR         create and step change the working directory to ".."
//   PB_FAULT_DESTROY_EXIT0 step returns PB_ERROR, then destroy calls exit(0)
//   PB_FAULT_TAU_UNDERFLOW step writes tau[-1] and tau[-2]
//   PB_FAULT_NAME_UAF      a telemetry name holds a comma; the names live in a page destroy unmaps
//   PB_FAULT_DESTROY_HANG  destroy never returns
//   PB_FAULT_DESTROY_SEGV  destroy dereferences NULL (after a completed run)
//   PB_FAULT_ERROR_OVERRUN create writes before and past its error buffer, then fails
//   PB_FAULT_DUP_NAMES     two telemetry channels share a name
//   PB_FAULT_BAD_UTF8      step returns PB_ERROR with a last_error that is not UTF-8
//   PB_FAULT_WRITE_INFO    create overwrites its const input: a joint name and the configuration
//   PB_FAULT_FILL          step takes every byte malloc() gives (in 64 KiB blocks), keeps them, returns PB_OK
//   PB_FAULT_MANY_NAMES    2001 telemetry channels, one more than the host takes
//   PB_FAULT_FORK          step forks three times: one copy never ends, one calls exit(5), one returns into the host
// and three that misbehave as soon as the file is loaded (dlopen runs their
// constructor), for `pushbench list`:
//   PB_FAULT_LOAD_SEGV     the constructor dereferences NULL
//   PB_FAULT_LOAD_HANG     the constructor never returns
//   PB_FAULT_LOAD_EXIT     the constructor calls exit(3)
// Written in C++ on purpose: the exceptions must cross the C ABI as a real
// plugin's would, without the SDK glue that catches them.
#include <pushbench/controller_abi.h>

#include <sys/mman.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

struct pb_controller {
  uint32_t num_joints = 0;
  double tick = 0;
  double values[2] = {0, 0};
  std::vector<char*> leaked;
  std::vector<void*> filled;  // PB_FAULT_FILL: from malloc()
  std::vector<std::string> many;  // PB_FAULT_MANY_NAMES
  std::vector<const char*> many_names;
  std::vector<double> many_values;
  const char* names[2] = {"tick", "tick2"};
  void* names_page = nullptr;  // PB_FAULT_NAME_UAF: where the names live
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
#elif defined(PB_FAULT_ERROR_OVERRUN)
  (void)info;
  error[-1] = 'x';
  std::memset(error, 'y', cap);
  error[cap] = '\0';
  return nullptr;
#else
  (void)error;
  (void)cap;
  auto* c = new pb_controller;
  c->num_joints = info->robot->num_joints;
  c->leaked.reserve(4096);
#ifdef PB_FAULT_FILL
  c->filled.reserve(1u << 17);  // up to 8 GiB of 64 KiB blocks without growing in step
#endif
#ifdef PB_FAULT_CHDIR
  if (chdir("..") != 0) return nullptr;
#endif
#ifdef PB_FAULT_WRITE_INFO
  const_cast<char*>(info->robot->joint_names[0])[0] = 'X';
  if (info->config_length > 0) const_cast<char*>(info->config_text)[0] = '#';
#endif
#ifdef PB_FAULT_NAME_UAF
  c->names_page = mmap(nullptr, 4096, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  char* text = static_cast<char*>(c->names_page);
  std::strcpy(text, "tick");
  std::strcpy(text + 16, "a,b");
  c->names[0] = text;
  c->names[1] = text + 16;
#endif
#ifdef PB_FAULT_DUP_NAMES
  c->names[1] = "tick";
#endif
#ifdef PB_FAULT_MANY_NAMES
  for (int i = 0; i < 2001; ++i) c->many.push_back("channel." + std::to_string(i));
  for (const auto& n : c->many) c->many_names.push_back(n.c_str());
  c->many_values.assign(c->many.size(), 0.0);
#endif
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
  c->values[0] = c->tick;
  if (!faulty(s)) return PB_OK;
#ifdef PB_FAULT_FORGE_STATE
  auto* forged = const_cast<pb_state*>(s);
  forged->time = 1e9;
  forged->base_position[2] = -50.0;
  const_cast<double*>(s->q)[0] = 2.5;
#endif
#ifdef PB_FAULT_CHDIR
  if (chdir("..") != 0) return PB_ERROR;
#endif
#if defined(PB_FAULT_DESTROY_EXIT0) || defined(PB_FAULT_BAD_UTF8)
  return PB_ERROR;
#endif
#ifdef PB_FAULT_FILL
  if (c->tick == 11) {
    while (c->filled.size() < c->filled.capacity()) {
      void* block = std::malloc(64u << 10);
      if (block == nullptr) break;
      c->filled.push_back(block);
    }
  }
#endif
#ifdef PB_FAULT_FORK
  if (c->tick == 11 && fork() == 0)
    for (;;) pause();
  if (c->tick == 11 && fork() == 0) std::exit(5);
  if (c->tick == 11) (void)fork();
#endif
#ifdef PB_FAULT_TAU_UNDERFLOW
  cmd->tau[-1] = 1.0;
  cmd->tau[-2] = 2.0;
#endif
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
#ifdef PB_FAULT_DESTROY_HANG
  for (volatile unsigned long k = 0;; k = k + 1) {
  }
#endif
#ifdef PB_FAULT_DESTROY_SEGV
  volatile int* p = nullptr;
  *p = 1;
#endif
  if (c->names_page) munmap(c->names_page, 4096);
  for (char* b : c->leaked) delete[] b;
  for (void* b : c->filled) std::free(b);
  delete c;
#ifdef PB_FAULT_DESTROY_EXIT0
  std::exit(0);
#endif
}

const char* last_error(const pb_controller*) {
#ifdef PB_FAULT_BAD_UTF8
  return "fault_plugin: \xff\xfe not UTF-8";
#else
  return "fault_plugin: step fails on purpose";
#endif
}

int32_t telemetry(const pb_controller* c, pb_telemetry* out) {
#if defined(PB_FAULT_NAME_UAF) || defined(PB_FAULT_DUP_NAMES)
  out->count = 2;
#else
  out->count = 1;
#endif
  out->names = c->names;
  out->values = c->values;
#ifdef PB_FAULT_MANY_NAMES
  out->count = static_cast<uint32_t>(c->many.size());
  out->names = c->many_names.data();
  out->values = c->many_values.data();
#endif
  return PB_OK;
}

const pb_controller_api kApi = {sizeof(pb_controller_api), PB_ABI_MAJOR, PB_ABI_MINOR, PB_FAULT_NAME, "0.0.1",
                                "fault-injection test plugin", create, reset, step, destroy, last_error, telemetry};

}  // namespace

extern "C" PB_EXPORT const pb_controller_api* pushbench_controller_entry(void) { return &kApi; }
