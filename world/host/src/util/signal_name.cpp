// Signal names for messages (signal_name.hpp).
#include "pushbench/host/util/signal_name.hpp"

#include <signal.h>

namespace pb::host {

std::string signalName(int s) {
  switch (s) {
    case SIGSEGV: return "SIGSEGV";
    case SIGBUS: return "SIGBUS";
    case SIGFPE: return "SIGFPE";
    case SIGILL: return "SIGILL";
    case SIGABRT: return "SIGABRT";
    case SIGKILL: return "SIGKILL";
    case SIGTERM: return "SIGTERM";
    case SIGINT: return "SIGINT";
    case SIGHUP: return "SIGHUP";
    case SIGXCPU: return "SIGXCPU";
    default: return "signal " + std::to_string(s);
  }
}

}  // namespace pb::host
