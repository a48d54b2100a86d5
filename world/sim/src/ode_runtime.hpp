// Process-wide ODE set-up: dInitODE2 once, and error/debug/message handlers that
// throw WorldError or record instead of printing and abort()ing.
#pragma once

#include <cstdint>
#include <string>

namespace pb::world::detail {

// Initialises ODE once per process and allocates its per-thread data for the calling thread.
void ensureOdeReady();

// Warnings ODE printed through dMessage on this thread (e.g. "LCP internal error").
std::uint64_t odeMessageCount();
std::string odeLastMessage();

}  // namespace pb::world::detail
