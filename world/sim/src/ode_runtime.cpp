#include "ode_runtime.hpp"

#include <ode/ode.h>

#include <cstdarg>
#include <cstdio>
#include <mutex>

#include "pushbench/world/world.hpp"

namespace pb::world::detail {
namespace {

thread_local std::uint64_t t_message_count = 0;
thread_local char t_last_message[256] = {0};

// ODE's error and debug handlers must not return; the defaults abort(). ODE is
// C++ built with unwind tables, so an exception gets back to the caller.
[[noreturn]] void throwHandler(int errnum, const char* msg, va_list ap) {
  char text[512];
  std::vsnprintf(text, sizeof text, msg, ap);
  throw WorldError(std::string("ODE: error ") + std::to_string(errnum) + ": " + text);
}

void recordHandler(int, const char* msg, va_list ap) {
  std::vsnprintf(t_last_message, sizeof t_last_message, msg, ap);
  ++t_message_count;
}

void errorHandler(int errnum, const char* msg, va_list ap) { throwHandler(errnum, msg, ap); }

}  // namespace

void ensureOdeReady() {
  static std::once_flag once;
  std::call_once(once, [] {
    dSetErrorHandler(&errorHandler);
    dSetDebugHandler(&errorHandler);
    dSetMessageHandler(&recordHandler);
    dInitODE2(0);
  });
  // Idempotent per thread; needed before collision on a new thread.
  dAllocateODEDataForThread(dAllocateMaskAll);
}

std::uint64_t odeMessageCount() { return t_message_count; }
std::string odeLastMessage() { return t_last_message; }

}  // namespace pb::world::detail
