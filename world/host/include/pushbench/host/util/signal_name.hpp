// The name a message gives a signal: a crashed child, an interrupted run.
#pragma once

#include <string>

namespace pb::host {

// "SIGSEGV", ..., or "signal N".
std::string signalName(int signal);

}  // namespace pb::host
